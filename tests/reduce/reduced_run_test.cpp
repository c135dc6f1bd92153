// One run's derived quantities and the single-dislocation regime flag (reduce/reduced_run.hpp)
// on constructed series whose answers are known in closed form.

#include "reduce/reduced_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/tsuji_damping.hpp"

namespace orowan::reduce {
namespace {

ShearRun constructed_run(double alpha) {
  ShearRun run;
  run.id = "0123456789abcdef";
  run.cells_x = 100;
  run.rows = 40;
  run.alpha = alpha;
  run.shear_rate = 0.5;
  run.friction = 0.1;
  run.restitution = 0.4;
  run.dislocation_speed = 0.02;
  run.sound_speed = 0.4;
  run.mobile_count = 4020;
  return run;
}

// Constant series (sigma_yy = P, sigma_xy = -mu P, deficit D) except a transient in the first
// half, which the final 20% never sees.
RecordedSeries constant_series(double pressure, double mu, double deficit, std::size_t n = 200) {
  RecordedSeries series;
  for (std::size_t t = 0; t < n; ++t) {
    const bool transient = t < n / 2;
    series.strain().push_back(0.01 * static_cast<double>(t));
    series.sigma_xx().push_back(pressure);
    series.sigma_yy().push_back(transient ? 2.0 * pressure : pressure);
    series.sigma_xy().push_back(transient ? 0.0 : -mu * pressure);
    series.coordination_deficit().push_back(transient ? 0.0 : deficit);
  }
  return series;
}

// Reference: the definitions, evaluated by hand. I = shear_rate d / sqrt(P/rho) =
// 0.5 * 1e-3 / sqrt(2000/1000) = 3.5355e-4; v_d/v_s = 0.05; kappa(0.4) from the Tsuji
// polynomial; N(6-Z) alpha^{3/2} = 20 * 0.05^{1.5} = 0.2236. Exact to rounding (1e-12).
TEST(ReducedRun, DerivedQuantitiesFollowTheirDefinitions) {
  const kernel::Material material;  // rho = 1000, d = 1e-3
  const ReducedRun reduced =
      reduce_run(constructed_run(0.05), constant_series(2000.0, 0.03, 20.0), material, {});
  EXPECT_NEAR(reduced.mu_b.mean, 0.03, 1e-12);
  EXPECT_NEAR(reduced.mu_b.error, 0.0, 1e-12);
  EXPECT_NEAR(reduced.sigma_yy.mean, 2000.0, 1e-9);
  EXPECT_NEAR(reduced.inertial_number, 0.5e-3 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(reduced.velocity_ratio, 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(reduced.kappa, kernel::tsuji_kappa(0.4));
  EXPECT_NEAR(reduced.scaled_deficit, 20.0 * std::pow(0.05, 1.5), 1e-12);
  EXPECT_EQ(reduced.records, 200);
  EXPECT_EQ(reduced.window_records, 40);
  EXPECT_NEAR(reduced.window_start_strain, 1.6, 1e-12);
  EXPECT_TRUE(reduced.single_dislocation);
}

// The flag N(6-Z) alpha^{3/2} <= threshold on both sides of the default 0.5, and with a
// configured threshold: alpha = 0.04 (alpha^{3/2} = 0.008), deficits 61 and 64 give 0.488 and
// 0.512.
TEST(ReducedRun, SingleDislocationRegimeFlag) {
  const kernel::Material material;
  const auto flag = [&](double deficit, double threshold) {
    ReductionSettings settings;
    settings.regime_threshold = threshold;
    return reduce_run(constructed_run(0.04), constant_series(1000.0, 0.01, deficit), material,
                      settings)
        .single_dislocation;
  };
  EXPECT_TRUE(flag(61.0, 0.5));
  EXPECT_FALSE(flag(64.0, 0.5));
  EXPECT_FALSE(flag(61.0, 0.4));
  EXPECT_TRUE(flag(64.0, 0.6));
}

// A crystal that lost its confinement (sigma_yy <= 0) has no mu_b or I and is never in the
// single-dislocation regime, even with a small deficit.
TEST(ReducedRun, UnconfinedRunHasNoFriction) {
  const kernel::Material material;
  const ReducedRun reduced =
      reduce_run(constructed_run(0.05), constant_series(-10.0, 0.01, 1.0), material, {});
  EXPECT_TRUE(std::isnan(reduced.mu_b.mean));
  EXPECT_TRUE(std::isnan(reduced.inertial_number));
  EXPECT_FALSE(reduced.single_dislocation);
}

}  // namespace
}  // namespace orowan::reduce
