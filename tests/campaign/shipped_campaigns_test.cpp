// The shipped campaigns keep the properties required of them and their comments state:
// paper.yaml is tested in run_plan_test.cpp; here demo.yaml (the README's main command: its
// campaign within scripts/demo's budget on 2 cores, v_d / v_s from ~0.01 to ~1, several
// dislocation passes per shear run, mu_p = 0 and one friction value) and tiny.yaml (the tests' campaign: under a minute on
// 2 cores, relaxations and shear runs with and without friction, checkpoints inside runs).
// Durations are the cost model's (engine/campaign/cost_model.hpp), not timings.

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/dislocation_speeds.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/campaign/schedule_estimate.hpp"
#include "kernel/bicrystal.hpp"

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

}  // namespace
}  // namespace orowan::engine
