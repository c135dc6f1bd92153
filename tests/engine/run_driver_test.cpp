// The one run loop (engine/farm/run_driver.hpp) against the kernel's own stepping, the reference:
// driving a shear run step by step records the same series and ends in the same state, bit for
// bit, as Simulation::advance(steps, record_interval); checkpoints fall on their multiples,
// a stop request checkpoints the step reached, and an adaptive run stops at a check step with
// the stopping rule's estimate of its own series.

#include "engine/farm/run_driver.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "kernel/simulation.hpp"

namespace orowan::engine {
namespace {

// A relaxed (8, 4) crystal ready to shear at rate 3 with mu_p = 0.1.
kernel::Simulation sheared_crystal() {
  kernel::Scene scene;
  scene.shape = {.cells_x = 8, .rows = 4, .alpha = 0.05};
  kernel::Simulation simulation(scene);
  simulation.start_relaxation();
  simulation.advance(700);
  simulation.start_shear({.shear_rate = 3.0, .friction = 0.1});
  return simulation;
}

TEST(RunDriver, EqualsTheKernelsOwnSteppingBitForBit) {
  kernel::Simulation reference = sheared_crystal();
  RecordedSeries expected;
  reference.advance(900, 50, [&](const kernel::Observables& o) { append(expected, o); });

  kernel::Simulation driven = sheared_crystal();
  RecordedSeries series;
  const DriveResult result = drive_run(driven, recording_only(900, 50), &series);
  EXPECT_EQ(result.end, DriveEnd::completed);
  EXPECT_EQ(driven.step(), 900);
  ASSERT_EQ(series.size(), 18u);  // records at 50, 100, ..., 900
  EXPECT_EQ(series.columns, expected.columns);
  EXPECT_EQ(driven.particles().x, reference.particles().x);
  EXPECT_EQ(driven.particles().omega, reference.particles().omega);
}

TEST(RunDriver, CheckpointsOnMultiplesAndWhereAStopArrives) {
  kernel::Simulation simulation = sheared_crystal();
  std::vector<std::pair<long, bool>> checkpoints;
  long asked = 0;
  const DriveHooks hooks{
      .checkpoint = [&](long step, bool periodic) { checkpoints.emplace_back(step, periodic); },
      .stop_requested = [&] { return ++asked == 520; },  // after step 520
      .snapshot = {}};
  RecordedSeries series;
  const DriveResult result = drive_run(simulation,
                                       {.steps = 900,
                                        .record_interval = 50,
                                        .checkpoint_interval = 200,
                                        .adaptive_stop = std::nullopt,
                                        .snapshot_interval = 0},
                                       &series, hooks);
  EXPECT_EQ(result.end, DriveEnd::interrupted);
  EXPECT_EQ(simulation.step(), 520);
  const std::vector<std::pair<long, bool>> expected = {{200, true}, {400, true}, {520, false}};
  EXPECT_EQ(checkpoints, expected);
  EXPECT_EQ(series.size(), 10u);  // records up to step 500
}

TEST(RunDriver, AdaptiveRunStopsAtACheckStepWithTheRulesEstimate) {
  kernel::Simulation simulation = sheared_crystal();
  // A loose target: reached at the first check past min_strain at this rate and size.
  const AdaptiveStop adaptive{.target_relative_error = 0.5,
                              .min_strain = 0.0,
                              .check_interval = 2000,
                              .window_fraction = 0.5};
  RecordedSeries series;
  const DriveResult result = drive_run(simulation,
                                       {.steps = 100000,
                                        .record_interval = 20,
                                        .checkpoint_interval = 0,
                                        .adaptive_stop = adaptive,
                                        .snapshot_interval = 0},
                                       &series);
  ASSERT_EQ(result.end, DriveEnd::converged);
  EXPECT_EQ(simulation.step() % adaptive.check_interval, 0);
  EXPECT_LT(simulation.step(), 100000);
  ASSERT_TRUE(result.stop_estimate.has_value());
  const MuBEstimate again = estimate_mu_b(series, adaptive.window_fraction);
  EXPECT_EQ(result.stop_estimate->mu_b, again.mu_b);
  EXPECT_LE(result.stop_estimate->relative_error, adaptive.target_relative_error);
}

}  // namespace
}  // namespace orowan::engine
