// The validity verdict on LAMMPS' own series: the spin-bound artefact is the protocol's, not
// orowan's, so the reducer's measures (reduce/validity.hpp) must flag a LAMMPS run of an
// audited cell at the study's time step and pass the same run below the spin bound.
//
// Cell: (50,20), alpha 0.09, e 0.2, mu_p 0.3, rate 1 /s, relaxed by orowan (30000 steps at
// mu_p = 0), then sheared by `lmp` for 1.2e5 steps at dt = 8.9e-6 s (1.18 dt_spin) and for
// 1.5e5 steps at 0.8 x 8.9e-6 s (0.94 dt_spin), observables every 400 (500) steps, the second
// half averaged. LAMMPS' virial has no r_y F_x component, so the series takes sigma_yx =
// sigma_xy: the wall check then compares the wall traction with the virial mu_b itself (which a
// valid run satisfies as well, its stress asymmetry being ~1e-6 of sigma_yy: tests/reduce/
// validity_test.cpp) and the asymmetry check is void; the wall traction, the rotational
// share of the kinetic energy and dt / dt_spin carry the verdict.
// Reference: the same verdict on orowan's own runs of this cell (tests/reduce/validity_test.cpp)
// and kernel/stability.hpp's bound. Each LAMMPS run takes ~30-60 s.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/simulation.hpp"
#include "reduce/validity.hpp"
#include "reference/lammps_run.hpp"
#include "stats/steady_value.hpp"

namespace orowan::testing {
namespace {

constexpr double study_time_step = 8.9e-6;

reduce::Validity lammps_verdict(double time_step_fraction, long steps, long interval) {
  kernel::Scene scene;
  scene.shape = {50, 20, 0.09};
  scene.restitution = 0.2;
  scene.time_step = time_step_fraction * study_time_step;
  kernel::Simulation relaxed(scene);
  relaxed.start_relaxation();
  relaxed.advance(30000);

  reference::LammpsJob job;
  job.scene = scene;
  job.particles = relaxed.particles();
  job.box = relaxed.box();
  job.protocol = kernel::WallProtocol::shear;
  job.shear_rate = 1.0;
  job.friction = 0.3;
  job.steps = steps;
  job.observable_interval = interval;
  const reference::LammpsResult lammps = reference::run_lammps(job);

  reduce::RecordedSeries series;
  for (const reference::LammpsObservables& o : lammps.observables) {
    if (o.step == 0) continue;  // the reducer's series start at the first recording step
    series.strain().push_back(job.shear_rate * static_cast<double>(o.step) * scene.time_step);
    series.sigma_xx().push_back(o.sigma_xx);
    series.sigma_yy().push_back(o.sigma_yy);
    series.sigma_xy().push_back(o.sigma_xy);
    series.sigma_yx().push_back(o.sigma_xy);  // not available from LAMMPS (see the top)
    series.wall_force_x().push_back(o.wall_force_x);
    series.kinetic_energy().push_back(o.translational_energy + o.rotational_energy);
    series.rotational_kinetic_energy().push_back(o.rotational_energy);
  }
  reduce::ShearRun run;
  run.cells_x = 50;
  run.rows = 20;
  run.alpha = 0.09;
  run.shear_rate = 1.0;
  run.friction = 0.3;
  run.restitution = 0.2;
  run.time_step = scene.time_step;
  run.length = relaxed.box().length;
  run.height = relaxed.box().height;
  run.depth = scene.material.diameter;
  const std::size_t begin = stats::steady_window_begin(series.sigma_yy().size(), 0.5);
  const stats::SteadyValue ratio = stats::steady_ratio(series.sigma_xy(), series.sigma_yy(), 0.5);
  const reduce::Validity v =
      reduce::assess_validity(run, series, begin, -ratio.mean, scene.material);
  ::testing::Test::RecordProperty("mu_b", fmt::format("{:.4g}", -ratio.mean));
  ::testing::Test::RecordProperty("mu_b_wall", fmt::format("{:.4g}", v.mu_b_wall));
  ::testing::Test::RecordProperty("rotational_energy_fraction",
                                  fmt::format("{:.3g}", v.rotational_energy_fraction));
  std::printf("LAMMPS dt = %.3g x 8.9e-6 s: mu_b %.4g, mu_b_wall %.4g, rotational share %.3g: %s\n",
              time_step_fraction, -ratio.mean, v.mu_b_wall, v.rotational_energy_fraction,
              v.validity_reason.empty() ? "valid" : v.validity_reason.c_str());
  return v;
}

TEST(ValidityCrossCheck, LammpsRunAboveTheSpinBoundIsFlagged) {
  if (!reference::find_lammps_executable()) GTEST_SKIP() << "lmp not on PATH";
  const reduce::Validity v = lammps_verdict(1.0, 120000, 400);
  EXPECT_FALSE(v.numerically_valid);
  EXPECT_NE(v.validity_reason.find("wall traction"), std::string::npos) << v.validity_reason;
  EXPECT_NE(v.validity_reason.find("rotational share"), std::string::npos) << v.validity_reason;
}

TEST(ValidityCrossCheck, LammpsRunBelowTheSpinBoundIsValid) {
  if (!reference::find_lammps_executable()) GTEST_SKIP() << "lmp not on PATH";
  const reduce::Validity v = lammps_verdict(0.8, 150000, 500);
  EXPECT_TRUE(v.numerically_valid) << v.validity_reason;
}

}  // namespace
}  // namespace orowan::testing
