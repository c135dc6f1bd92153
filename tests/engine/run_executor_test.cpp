// Runs interrupted and resumed from their checkpoint files end bit-identical to runs that went
// straight through (engine/farm/run_executor.hpp): the checkpoint stores every array of the
// kernel's state exactly, and a shear run restores its relaxation's stored state.

#include "engine/farm/run_executor.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/checkpoint/checkpoint_file.hpp"
#include "kernel/simulation.hpp"
#include "tiny_campaign_text.hpp"

namespace orowan::engine {
namespace {

class RunExecutorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("orowan_executor_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::string directory(const char* name) const { return (root_ / name).string(); }

  const Campaign campaign_ = parse_campaign(testing::tiny_campaign_yaml(), "tiny.yaml");
  const RunPlan plan_ = plan_runs(campaign_);
  std::filesystem::path root_;
};

// Stops after `stop_after` steps of this job (never if 0).
RunHooks stop_after(long steps) {
  auto count = std::make_shared<long>(0);
  RunHooks hooks;
  hooks.stop_requested = [count, steps] { return steps > 0 && ++*count >= steps; };
  return hooks;
}

void expect_same_state(const ParticleState& a, const ParticleState& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.contacts, b.contacts);
}

TEST_F(RunExecutorTest, InterruptedRunsResumeBitForBit) {
  // Frictional shear run (history, spins) from relaxation 0: plan order is rate, then mu_p.
  std::size_t shear = plan_.relaxation_count;
  while (plan_.runs[shear].shear.friction == 0.0 || plan_.runs[shear].relaxation_index != 0) {
    ++shear;
  }
  const std::string straight = directory("straight"), resumed = directory("resumed");

  const ExecutedRun relaxed_straight = execute_run(plan_, 0, straight, {});
  ASSERT_EQ(relaxed_straight.outcome, RunOutcome::completed);
  EXPECT_EQ(relaxed_straight.steps_done, 700);
  const ExecutedRun first = execute_run(plan_, 0, resumed, stop_after(123));
  ASSERT_EQ(first.outcome, RunOutcome::interrupted);
  EXPECT_EQ(first.steps_done, 123);
  EXPECT_TRUE(std::filesystem::exists(run_checkpoint_path(resumed, plan_.runs[0].id)));
  const ExecutedRun relaxed_resumed = execute_run(plan_, 0, resumed, {});
  ASSERT_EQ(relaxed_resumed.outcome, RunOutcome::completed);
  EXPECT_EQ(relaxed_resumed.restarts, 1);
  EXPECT_EQ(relaxed_resumed.steps_this_job, 700 - 123);
  expect_same_state(relaxed_straight.state, relaxed_resumed.state);

  const ExecutedRun shear_straight = execute_run(plan_, shear, straight, {});
  ASSERT_EQ(shear_straight.outcome, RunOutcome::completed);
  ASSERT_EQ(shear_straight.series.size(), 900u / 50u);
  // Interrupted twice: inside the first checkpoint interval, then past a periodic checkpoint.
  ASSERT_EQ(execute_run(plan_, shear, resumed, stop_after(77)).outcome, RunOutcome::interrupted);
  const ExecutedRun second = execute_run(plan_, shear, resumed, stop_after(400));
  ASSERT_EQ(second.outcome, RunOutcome::interrupted);
  EXPECT_EQ(second.steps_done, 477);
  const ExecutedRun shear_resumed = execute_run(plan_, shear, resumed, {});
  ASSERT_EQ(shear_resumed.outcome, RunOutcome::completed);
  EXPECT_EQ(shear_resumed.restarts, 2);
  for (std::size_t k = 0; k < observable_count; ++k) {
    EXPECT_EQ(shear_straight.series.columns[k], shear_resumed.series.columns[k])
        << store_layout::observables[k];
  }
  expect_same_state(shear_straight.state, shear_resumed.state);
}

// Snapshots (engine/store/snapshot_series.hpp) every 150 of the 900 shear steps: 6 of them, at
// steps 150, 300, ..., 900; the last is the final configuration bit for bit (same step), each
// strain is the recorded series' strain at its step, and a run interrupted twice (before and
// after a periodic checkpoint, the second time past three snapshots) ends with the same
// snapshots as one that went straight through.
TEST_F(RunExecutorTest, SnapshotsAreTakenAtTheirStepsAndSurviveResume) {
  const Campaign campaign =
      parse_campaign(testing::tiny_campaign_yaml("[1, 3]", ", snapshot_interval: 150"), "s.yaml");
  const RunPlan plan = plan_runs(campaign);
  std::size_t shear = plan.relaxation_count;
  while (plan.runs[shear].shear.friction == 0.0) ++shear;  // history and spins
  const PlannedRun& run = plan.runs[shear];
  ASSERT_EQ(run.snapshot_interval, 150);
  const std::string straight = directory("straight"), resumed = directory("resumed");
  for (const std::string& checkpoints : {straight, resumed}) {
    ASSERT_EQ(execute_run(plan, run.relaxation_index, checkpoints, {}).outcome,
              RunOutcome::completed);
  }

  const ExecutedRun whole = execute_run(plan, shear, straight, {});
  ASSERT_EQ(whole.outcome, RunOutcome::completed);
  const SnapshotSeries& snapshots = whole.snapshots;
  ASSERT_EQ(snapshots.size(), 900u / 150u);
  ASSERT_EQ(snapshots.states.size(), snapshots.size());
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const auto step = static_cast<std::int64_t>(150 * (k + 1));
    EXPECT_EQ(snapshots.step[k], step);
    // Record r is taken at step 50 (r + 1).
    const std::size_t record = static_cast<std::size_t>(step / 50 - 1);
    EXPECT_EQ(whole.series.columns[0].at(record), static_cast<double>(step));
    EXPECT_EQ(snapshots.strain[k], whole.series.columns[1].at(record)) << k;
    EXPECT_EQ(snapshots.time[k], static_cast<double>(step) * run.scene.time_step) << k;
    EXPECT_EQ(snapshots.states[k].size(), whole.state.size());
  }
  expect_same_state(snapshots.states.back(), whole.state);
  EXPECT_NE(snapshots.states.front().x, whole.state.x) << "the shear moved the particles";

  ASSERT_EQ(execute_run(plan, shear, resumed, stop_after(77)).outcome, RunOutcome::interrupted);
  const ExecutedRun second = execute_run(plan, shear, resumed, stop_after(400));
  ASSERT_EQ(second.outcome, RunOutcome::interrupted);
  EXPECT_EQ(second.snapshots.size(), 3u) << "steps 150, 300, 450 of the 477 done";
  const ExecutedRun resumed_run = execute_run(plan, shear, resumed, {});
  ASSERT_EQ(resumed_run.outcome, RunOutcome::completed);
  EXPECT_EQ(resumed_run.restarts, 2);
  ASSERT_EQ(resumed_run.snapshots.size(), snapshots.size());
  EXPECT_EQ(resumed_run.snapshots.step, snapshots.step);
  EXPECT_EQ(resumed_run.snapshots.strain, snapshots.strain);
  EXPECT_EQ(resumed_run.snapshots.time, snapshots.time);
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    expect_same_state(resumed_run.snapshots.states[k], snapshots.states[k]);
  }
}

// Without protocol.snapshot_interval a shear run keeps no snapshots.
TEST_F(RunExecutorTest, NoSnapshotsWithoutAnInterval) {
  const std::size_t shear = plan_.relaxation_count;
  ASSERT_EQ(execute_run(plan_, plan_.runs[shear].relaxation_index, directory("c"), {}).outcome,
            RunOutcome::completed);
  const ExecutedRun executed = execute_run(plan_, shear, directory("c"), {});
  ASSERT_EQ(executed.outcome, RunOutcome::completed);
  EXPECT_EQ(executed.snapshots.size(), 0u);
}

TEST_F(RunExecutorTest, ShearRunStartsFromTheStoredRelaxedState) {
  // Reference: relaxation and shear in one Simulation, as `orowan simulate` runs them.
  const std::size_t shear = plan_.relaxation_count;
  const PlannedRun& run = plan_.runs[shear];
  kernel::Simulation simulation(run.scene);
  simulation.start_relaxation();
  simulation.advance(plan_.runs[run.relaxation_index].steps, run.record_interval);
  simulation.start_shear(run.shear);
  std::vector<double> strain;
  simulation.advance(run.steps, run.record_interval,
                     [&](const kernel::Observables& o) { strain.push_back(o.strain); });

  const std::string checkpoints = directory("checkpoints");
  ASSERT_EQ(execute_run(plan_, run.relaxation_index, checkpoints, {}).outcome,
            RunOutcome::completed);
  EXPECT_TRUE(std::filesystem::exists(
      relaxed_state_path(checkpoints, plan_.runs[run.relaxation_index].id)));
  const ExecutedRun executed = execute_run(plan_, shear, checkpoints, {});
  EXPECT_EQ(executed.series.columns[1], strain);
  EXPECT_EQ(executed.state.x, simulation.particles().x);
  EXPECT_EQ(executed.state.vx, simulation.particles().vx);
}

// The checkpoint directory lost: the shear run recomputes its relaxation's state (the same
// state, bit for bit: damaged_checkpoint_test.cpp) and stores it again for the other runs.
TEST_F(RunExecutorTest, MissingRelaxedStateIsRecomputedAndStored) {
  const PlannedRun& shear = plan_.runs[plan_.relaxation_count];
  EXPECT_EQ(execute_run(plan_, plan_.relaxation_count, directory("empty"), {}).outcome,
            RunOutcome::completed);
  const std::string relaxed =
      relaxed_state_path(directory("empty"), plan_.runs[shear.relaxation_index].id);
  EXPECT_TRUE(std::filesystem::exists(relaxed));
}

}  // namespace
}  // namespace orowan::engine
