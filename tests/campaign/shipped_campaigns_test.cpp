// The shipped campaigns keep the properties required of them and their comments state:
// paper.yaml is tested in run_plan_test.cpp; here demo.yaml (the README's main command: its
// campaign within scripts/demo's budget on 2 cores, v_d / v_s from ~0.01 to ~1, several
// dislocation passes per shear run, mu_p = 0 and one friction value) and tiny.yaml (the tests'
// campaign: under a minute on 2 cores, relaxations and shear runs with and without friction,
// checkpoints inside runs) and paper-fast.yaml (the study's grid of paper-stable.yaml at up to
// 1.25 times its step, over the same simulated times). Durations are the cost model's
// (engine/campaign/cost_model.hpp), not timings.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/dislocation_speeds.hpp"
#include "engine/campaign/expected_cost.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/campaign/schedule_estimate.hpp"
#include "kernel/bicrystal.hpp"
#include "kernel/stability.hpp"

namespace orowan::engine {
namespace {

Campaign shipped(const char* name) {
  return load_campaign(std::string(OROWAN_CAMPAIGNS_DIR) + "/" + name);
}

// With 2 cores, `mpirun -np 3`: 2 workers.
constexpr int demo_workers = 2;

// scripts/demo's budget on a fresh 2-core machine is 6 minutes: apt ~1 min and the orowan
// target's build ~3 min leave ~2 min for the campaign and its reduction. The upper bound
// (every run at full length) stays under 3 minutes; adaptive stopping takes it below 2.
TEST(ShippedCampaigns, DemoFitsScriptsDemoBudgetOnTwoCores) {
  const RunPlan plan = plan_runs(shipped("demo.yaml"));
  const ScheduleEstimate estimate = estimate_schedule(plan, demo_workers);
  EXPECT_LT(estimate.makespan, 180.0);
  // ... and is not trivially short: it is meant to use most of that budget on physics.
  EXPECT_GT(estimate.makespan, 60.0);
}

TEST(ShippedCampaigns, DemoSpansTheDislocationSpeedRange) {
  const Campaign demo = shipped("demo.yaml");
  const RunPlan plan = plan_runs(demo);
  // For every alpha, the ratio v_d / v_s reaches from slow glide, about 0.01 (0.013 - 0.017 at
  // the slowest rate), to about 1 or beyond, over two decades.
  for (const double alpha : demo.grids[0].alpha) {
    double slowest = 1e300, fastest = 0.0;
    for (std::size_t i = plan.relaxation_count; i < plan.runs.size(); ++i) {
      const PlannedRun& run = plan.runs[i];
      if (run.scene.shape.alpha != alpha) continue;
      const kernel::BicrystalGeometry geometry =
          kernel::bicrystal_geometry(run.scene.shape, run.scene.material);
      const double ratio = dislocation_speed(geometry, run.shear.shear_rate) /
                           sound_speed(run.scene.material, alpha);
      slowest = std::min(slowest, ratio);
      fastest = std::max(fastest, ratio);
    }
    EXPECT_LE(slowest, 0.02) << alpha;
    EXPECT_GE(fastest, 0.9) << alpha;
    EXPECT_GE(fastest / slowest, 50.0) << alpha;
  }
}

TEST(ShippedCampaigns, DemoShearRunsSeeSeveralDislocationPasses) {
  const Campaign demo = shipped("demo.yaml");
  const RunPlan plan = plan_runs(demo);
  for (std::size_t i = plan.relaxation_count; i < plan.runs.size(); ++i) {
    const PlannedRun& run = plan.runs[i];
    const kernel::BicrystalGeometry geometry =
        kernel::bicrystal_geometry(run.scene.shape, run.scene.material);
    const double passes =
        run.steps * run.scene.time_step / dislocation_pass_time(geometry, run.shear.shear_rate);
    EXPECT_GE(passes, 5.0) << run.id;
  }
}

TEST(ShippedCampaigns, DemoHasFrictionlessAndOneFrictionalValue) {
  const Campaign demo = shipped("demo.yaml");
  ASSERT_EQ(demo.grids[0].friction.size(), 2u);
  EXPECT_EQ(std::count(demo.grids[0].friction.begin(), demo.grids[0].friction.end(), 0.0), 1);
}

TEST(ShippedCampaigns, TinyIsShortAndCoversBothLawsAndCheckpoints) {
  const Campaign tiny = shipped("tiny.yaml");
  const RunPlan plan = plan_runs(tiny);
  EXPECT_LT(estimate_schedule(plan, 2).makespan, 60.0);
  EXPECT_GE(plan.relaxation_count, 1u);
  bool frictionless = false, frictional = false;
  for (std::size_t i = plan.relaxation_count; i < plan.runs.size(); ++i) {
    (plan.runs[i].shear.friction > 0.0 ? frictional : frictionless) = true;
  }
  EXPECT_TRUE(frictionless);
  EXPECT_TRUE(frictional);
  EXPECT_LT(tiny.protocol.checkpoint_interval, tiny.protocol.shear_steps);
}

// paper-fast.yaml is paper-stable.yaml's grid with a larger cap on the step: the same shear
// runs, each at a step at least paper-stable's, at most its own max and below its bounds, covering
// the same simulated shear time and recording at the same simulated times (each to within one of
// its steps); and it costs less.
TEST(ShippedCampaigns, PaperFastIsPaperStableAtTheSameSimulatedTimes) {
  const Campaign fast_campaign = shipped("paper-fast.yaml");
  const RunPlan fast = plan_runs(fast_campaign);
  const RunPlan stable = plan_runs(shipped("paper-stable.yaml"));
  using Point = std::tuple<int, int, double, double, double, double>;
  const auto point = [](const PlannedRun& run) {
    return Point{run.scene.shape.cells_x, run.scene.shape.rows, run.scene.shape.alpha,
                 run.scene.restitution,   run.shear.shear_rate, run.shear.friction};
  };
  std::map<Point, const PlannedRun*> stable_runs;
  for (std::size_t i = stable.relaxation_count; i < stable.runs.size(); ++i)
    stable_runs[point(stable.runs[i])] = &stable.runs[i];
  ASSERT_EQ(fast.shear_count(), stable.shear_count());
  double fast_cost = 0.0, stable_cost = 0.0;
  for (std::size_t i = fast.relaxation_count; i < fast.runs.size(); ++i) {
    const PlannedRun& run = fast.runs[i];
    SCOPED_TRACE(run.id);
    const auto match = stable_runs.find(point(run));
    ASSERT_NE(match, stable_runs.end());
    const PlannedRun& reference = *match->second;
    const double dt = run.scene.time_step, reference_dt = reference.scene.time_step;
    EXPECT_GE(dt, reference_dt);
    EXPECT_LE(dt, fast_campaign.time_step.max);
    const kernel::Scene& scene = run.scene;
    EXPECT_LE(dt, kernel::max_stable_time_step(scene.material, scene.shape.alpha));
    if (run.shear.friction > 0.0) {
      EXPECT_LE(dt, kernel::max_stable_spin_time_step(scene.material, scene.shape.alpha,
                                                      scene.restitution));
    }
    // Each run covers its simulated time to within one of its own steps.
    const double one_step_each = dt + reference_dt;
    EXPECT_NEAR(run.steps * dt, reference.steps * reference_dt, one_step_each);
    EXPECT_NEAR(run.record_interval * dt, reference.record_interval * reference_dt, one_step_each);
    EXPECT_TRUE(run.adaptive_stop.has_value());
    fast_cost += estimated_core_seconds(run);
    stable_cost += estimated_core_seconds(reference);
  }
  // Even at full length (no adaptive stopping) the larger step saves a tenth of the cost.
  EXPECT_LT(fast_cost, 0.9 * stable_cost);
}

}  // namespace
}  // namespace orowan::engine
