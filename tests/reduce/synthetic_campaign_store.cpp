// reduce_synthetic_campaign_store OUT.h5 [--all-failed]: a synthetic store of a small campaign grid
// (2 sizes, 3 alpha, 6 rates, 2 mu_p, 2 e) for the figure test. Its series follow the study's
// empirical friction law with AR(1) noise after a transient, so every figure has data:
//   sigma_yy = P = k_n (alpha d)^{3/2} / d^2 (a Hertz contact force per d^2),
//   sigma_xy = -mu_b P with mu_b = 2.3e-4 + 2.0 mu_p + 0.33 kappa alpha^{1/2} x + 0.72 x^3,
//   N(6-Z)   = (0.1 + 3 x^2) / alpha^{3/2}    (x = v_d/v_s; single dislocation below x ~ 0.37),
// and its final configurations are the frozen bicrystals with their contact numbers.
// --all-failed marks every shear run failed (the figures must then say "no data").

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "engine/campaign/dislocation_speeds.hpp"
#include "engine/mpi/environment.hpp"
#include "kernel/bicrystal.hpp"
#include "kernel/material.hpp"
#include "kernel/tsuji_damping.hpp"
#include "reduce/empirical_fit.hpp"
#include "tests/stats/ar1.hpp"
#include "tests/reduce/synthetic_store.hpp"

namespace {

using orowan::reduce::testing::observable_index;

constexpr const char* campaign_yaml = R"(name: synthetic_figures
store: synthetic_figures.h5
material: {density: 1000, diameter: 1.0e-3, youngs_modulus: 1.0e6, poisson_ratio: 0.45}
time_step: 8.9e-6
protocol: {relaxation_steps: 10, shear_steps: 50000, record_interval: 100, checkpoint_interval: 10000}
grid:
  sizes: [[40, 10], [80, 10]]
  alpha: [0.03, 0.05, 0.09]
  shear_rate: [0.3, 1, 3, 10, 30, 60]
  friction: [0, 0.1]
  restitution: [0.4, 0.8]
)";

orowan::engine::RecordedSeries law_series(const orowan::engine::PlannedRun& run,
                                          std::size_t shear_index) {
  const std::size_t records = static_cast<std::size_t>(run.steps / run.record_interval);
  orowan::engine::RecordedSeries series = orowan::reduce::testing::zero_series(run, records);
  const orowan::kernel::Material& material = run.scene.material;
  const double alpha = run.scene.shape.alpha;
  const double d = material.diameter;
  const auto geometry = orowan::kernel::bicrystal_geometry(run.scene.shape, material);
  const double x = orowan::engine::dislocation_speed(geometry, run.shear.shear_rate) /
                   orowan::engine::sound_speed(material, alpha);
  orowan::reduce::EmpiricalModel law;
  law.parameters = orowan::reduce::EmpiricalModel::study;
  const double mu_b = law.mu_b(
      {0.0, run.shear.friction, orowan::kernel::tsuji_kappa(run.scene.restitution), alpha, x});
  const double pressure =
      orowan::kernel::hertz_stiffness(material) * std::pow(alpha * d, 1.5) / (d * d);
  const double deficit = (0.1 + 3.0 * x * x) / std::pow(alpha, 1.5);
  std::mt19937_64 random(shear_index);
  const auto a = orowan::reduce::testing::ar1_series(records, 0.8, 0.02 * pressure, random);
  const auto b = orowan::reduce::testing::ar1_series(records, 0.8, 0.05 * mu_b * pressure, random);
  const auto c = orowan::reduce::testing::ar1_series(records, 0.8, 0.05 * deficit + 0.3, random);
  for (std::size_t t = 0; t < records; ++t) {
    const double approach = 1.0 - std::exp(-10.0 * static_cast<double>(t) / records);
    const double sigma_yy = pressure * (1.0 + 0.3 * (1.0 - approach)) + a[t];
    series.columns[observable_index("sigma_yy")][t] = sigma_yy;
    series.columns[observable_index("sigma_xx")][t] = sigma_yy;
    series.columns[observable_index("sigma_xy")][t] = -mu_b * approach * sigma_yy + b[t];
    series.columns[observable_index("coordination_deficit")][t] = deficit * approach + c[t];
  }
  return series;
}

}  // namespace

int main(int argc, char** argv) {
  const bool all_failed = argc == 3 && std::string(argv[2]) == "--all-failed";
  if (argc != 2 && !all_failed) {
    std::fprintf(stderr, "usage: %s OUT.h5 [--all-failed]\n", argv[0]);
    return 2;
  }
  const orowan::mpi::Environment mpi(argc, argv);
  orowan::reduce::testing::SyntheticStore spec;
  spec.yaml = campaign_yaml;
  spec.series = law_series;
  if (all_failed)
    for (std::size_t k = 0; k < 144; ++k) spec.failed_shear_runs.insert(k);
  orowan::reduce::testing::write_synthetic_store(argv[1], spec);
  return 0;
}
