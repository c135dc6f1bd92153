// The validity verdict (reduce/validity.hpp) on short real shear runs above and below the spin
// bound of stick contacts, and on frictionless runs that are valid by construction.
//
// References:
//  - kernel/stability.hpp: at e = 0.2, alpha = 0.09 the spin bound is dt_spin = 0.85 x 8.9e-6 s,
//    so the study's dt is above it and 0.8 x 8.9e-6 s = 0.94 dt_spin below it. Above it every
//    stick contact rings at the time step: the run completes, but its wall traction, torque
//    balance and spin energy stop agreeing with the virial.
//  - A frictionless run has central contact forces only: stress asymmetry 0 to round-off, no
//    spin energy, and (steady state) wall traction = (N_y + 1)/N_y x the virial -sigma_yx.
// Scenes: (50,20), 30000 relaxation steps, 1.6e5 shear steps at rate 1 /s (strain 1.4), the
// second half averaged; each run takes a few seconds.

#include "reduce/validity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stats/steady_value.hpp"
#include "tests/reduce/sheared_crystal.hpp"

namespace orowan::reduce::test {
namespace {

kernel::Scene scene_of(double alpha, double restitution, double time_step) {
  kernel::Scene scene;
  scene.shape = {50, 20, alpha};
  scene.restitution = restitution;
  scene.time_step = time_step;
  return scene;
}

Validity verdict_of(const ShearedCrystal& crystal) {
  const std::size_t begin = stats::steady_window_begin(crystal.series.sigma_yy().size(), 0.5);
  const stats::SteadyValue ratio =
      stats::steady_ratio(crystal.series.sigma_xy(), crystal.series.sigma_yy(), 0.5);
  const Validity v =
      assess_validity(crystal.run, crystal.series, begin, -ratio.mean, kernel::Material{});
  std::printf(
      "mu_b %.4g wall %.4g mismatch %.3g +- %.2g asym %.3g +- %.2g rot %.3g dt/dt_spin %.3f: %s\n",
      -ratio.mean, v.mu_b_wall, v.wall_mismatch, v.wall_mismatch_error, v.stress_asymmetry,
      v.stress_asymmetry_error, v.rotational_energy_fraction, v.time_step_over_spin_bound,
      v.validity_reason.c_str());
  return v;
}

constexpr double study_time_step = 8.9e-6;
constexpr long relaxation = 30000, shear = 160000, record = 400;

TEST(Validity, FrictionalRunAboveTheSpinBoundIsFlagged) {
  const auto scene = scene_of(0.09, 0.2, study_time_step);
  const ShearedCrystal crystal = shear_crystal(scene, {1.0, 0.3}, relaxation, shear, record);
  ASSERT_FALSE(crystal.failed);
  const Validity v = verdict_of(crystal);
  EXPECT_FALSE(v.numerically_valid);
  EXPECT_GT(v.time_step_over_spin_bound, 1.0);
  // Flagged by its measures, not only by the bound.
  EXPECT_NE(v.validity_reason.find("wall traction"), std::string::npos) << v.validity_reason;
}

TEST(Validity, SameRunBelowTheSpinBoundIsValid) {
  const auto scene = scene_of(0.09, 0.2, 0.8 * study_time_step);
  const ShearedCrystal crystal =
      shear_crystal(scene, {1.0, 0.3}, relaxation * 5 / 4, shear * 5 / 4, record * 5 / 4);
  ASSERT_FALSE(crystal.failed);
  const Validity v = verdict_of(crystal);
  EXPECT_TRUE(v.numerically_valid) << v.validity_reason;
  EXPECT_LT(v.time_step_over_spin_bound, 1.0);
}

TEST(Validity, FrictionlessRunIsValidWithSymmetricStress) {
  const auto scene = scene_of(0.05, 0.4, study_time_step);
  const ShearedCrystal crystal = shear_crystal(scene, {1.0, 0.0}, relaxation, shear, record);
  ASSERT_FALSE(crystal.failed);
  const Validity v = verdict_of(crystal);
  EXPECT_TRUE(v.numerically_valid) << v.validity_reason;
  EXPECT_EQ(v.time_step_over_spin_bound, 0.0);
  EXPECT_EQ(v.rotational_energy_fraction, 0.0);  // no spin integration at mu_p = 0
  EXPECT_LT(std::abs(v.stress_asymmetry), 1e-12);
}

TEST(Validity, FrictionalRunAtE04IsValid) {
  const auto scene = scene_of(0.05, 0.4, study_time_step);
  const ShearedCrystal crystal = shear_crystal(scene, {1.0, 0.1}, relaxation, shear, record);
  ASSERT_FALSE(crystal.failed);
  const Validity v = verdict_of(crystal);
  EXPECT_TRUE(v.numerically_valid) << v.validity_reason;
}

}  // namespace
}  // namespace orowan::reduce::test
