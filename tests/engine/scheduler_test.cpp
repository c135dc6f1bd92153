// The master's scheduling rules (engine/farm/scheduler.hpp) on a hand-made plan.

#include "engine/farm/scheduler.hpp"

#include <gtest/gtest.h>

namespace orowan::engine {
namespace {

// Two relaxations (costs 1 and 5) and four shear runs: runs 2, 3 start from relaxation 0,
// runs 4, 5 from relaxation 1; shear costs 10, 30, 20, 40.
RunPlan hand_made_plan() {
  RunPlan plan;
  const double costs[] = {1, 5, 10, 30, 20, 40};
  for (int i = 0; i < 6; ++i) {
    PlannedRun run;
    run.kind = i < 2 ? RunKind::relaxation : RunKind::shear;
    run.id = "run" + std::to_string(i);
    run.relaxation_index = i < 2 ? i : (i < 4 ? 0 : 1);
    run.estimated_cost = costs[i];
    plan.runs.push_back(run);
  }
  plan.relaxation_count = 2;
  return plan;
}

TEST(Scheduler, RelaxationsFirstThenLongestReadyShearRun) {
  const RunPlan plan = hand_made_plan();
  Scheduler scheduler(plan, std::vector<RunStatus>(6, RunStatus::pending));
  EXPECT_EQ(scheduler.next(), 1u) << "longest relaxation first";
  EXPECT_EQ(scheduler.next(), 0u);
  EXPECT_EQ(scheduler.next(), std::nullopt) << "no shear run before its relaxation is done";
  scheduler.finish(0, true);
  EXPECT_EQ(scheduler.next(), 3u) << "relaxation 0 done: its longest shear run";
  EXPECT_EQ(scheduler.next(), 2u);
  EXPECT_EQ(scheduler.next(), std::nullopt) << "relaxation 1 still running";
  scheduler.finish(1, true);
  EXPECT_EQ(scheduler.next(), 5u);
  scheduler.release(5);  // interrupted: pending again
  EXPECT_EQ(scheduler.next(), 5u);
  EXPECT_EQ(scheduler.next(), 4u);
  EXPECT_FALSE(scheduler.complete());
  for (std::size_t run : {2u, 3u, 4u, 5u}) scheduler.finish(run, true);
  EXPECT_TRUE(scheduler.complete());
  EXPECT_EQ(scheduler.counts().done, 6u);
}

TEST(Scheduler, FailedRelaxationFailsItsShearRunsOnly) {
  const RunPlan plan = hand_made_plan();
  Scheduler scheduler(plan, std::vector<RunStatus>(6, RunStatus::pending));
  ASSERT_EQ(scheduler.next(), 1u);
  ASSERT_EQ(scheduler.next(), 0u);
  EXPECT_EQ(scheduler.finish(1, false), (std::vector<std::size_t>{4, 5}));
  scheduler.finish(0, true);
  EXPECT_EQ(scheduler.next(), 3u);
  EXPECT_EQ(scheduler.next(), 2u);
  EXPECT_EQ(scheduler.next(), std::nullopt);
  const RunCounts counts = scheduler.counts();
  EXPECT_EQ(counts.failed, 3u);
  EXPECT_EQ(counts.running, 2u);
}

TEST(Scheduler, ResumesFromStoredStates) {
  const RunPlan plan = hand_made_plan();
  // As a crash leaves it: relaxation 0 done, shear run 3 running (interrupted), 2 done,
  // relaxation 1 failed but its shear runs still pending.
  Scheduler scheduler(plan, {RunStatus::done, RunStatus::failed, RunStatus::done,
                             RunStatus::running, RunStatus::pending, RunStatus::pending});
  EXPECT_EQ(scheduler.fail_orphans(), (std::vector<std::size_t>{4, 5}));
  EXPECT_EQ(scheduler.next(), 3u) << "an interrupted run is pending again";
  EXPECT_EQ(scheduler.next(), std::nullopt);
}

}  // namespace
}  // namespace orowan::engine
