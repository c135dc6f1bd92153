// The time-step policy (engine/campaign/run_timing.hpp) and campaigns of several grids.
//
// References: kernel/stability.hpp's bounds (dt_spin(alpha, e), the Hertz bound) and the
// policy's definition: a stable run takes dt <= safety x each of its bounds and <= max, covers
// the protocol's simulated time to within one step and records at the protocol's simulated
// times exactly (record_interval x dt is the same for every run, to rounding).

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "campaign_text.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/campaign/run_timing.hpp"
#include "engine/campaign/spin_stability.hpp"
#include "kernel/stability.hpp"

namespace orowan::engine {
namespace {

using testing::error_of;
using testing::join;
using testing::parse;
using testing::valid_lines;

// The test campaign at e = 0.2 (where dt_spin < 8.9e-6 s for alpha >= 0.05) with `time_step`.
std::string campaign_with_time_step(const std::vector<std::string>& time_step_lines) {
  std::vector<std::string> lines = valid_lines();
  lines.at(18) = "  restitution: [0.2, 0.4]";
  lines.erase(lines.begin() + 7);  // "time_step: 8.9e-6"
  lines.insert(lines.begin() + 7, time_step_lines.begin(), time_step_lines.end());
  return join(lines);
}

const std::vector<std::string> stable_lines = {"time_step:", "  max: 8.9e-6", "  policy: stable",
                                               "  safety: 0.9"};

TEST(TimeStepPolicy, FixedPolicyKeepsEveryRunAtTheCampaignStep) {
  const Campaign campaign = parse(campaign_with_time_step({"time_step: 8.9e-6"}));
  EXPECT_EQ(campaign.time_step.policy, TimeStepPolicy::fixed);
  for (const PlannedRun& run : plan_runs(campaign).runs) {
    EXPECT_EQ(run.scene.time_step, 8.9e-6);
    EXPECT_EQ(run.record_interval, campaign.protocol.record_interval);
  }
  // The same campaign written as a map with policy fixed is the same plan.
  const Campaign as_map =
      parse(campaign_with_time_step({"time_step:", "  max: 8.9e-6", "  policy: fixed"}));
  const RunPlan a = plan_runs(campaign), b = plan_runs(as_map);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) EXPECT_EQ(a.runs[i].id, b.runs[i].id);
}

TEST(TimeStepPolicy, StableRunsStayBelowTheirBoundsAndRecordAtTheSameTimes) {
  const Campaign campaign = parse(campaign_with_time_step(stable_lines));
  const Protocol& written = campaign.protocol;
  const double record_time = written.record_interval * campaign.time_step.max;
  const double shear_time = written.shear_steps * campaign.time_step.max;
  std::size_t smaller = 0;
  for (const PlannedRun& run : plan_runs(campaign).runs) {
    const double dt = run.scene.time_step;
    const double alpha = run.scene.shape.alpha, e = run.scene.restitution;
    EXPECT_LE(dt, campaign.time_step.max);
    EXPECT_LE(dt, 0.9 * kernel::max_stable_time_step(campaign.material, alpha) * (1 + 1e-12));
    if (run.kind == RunKind::shear && run.shear.friction > 0.0) {
      const double spin = kernel::max_stable_spin_time_step(campaign.material, alpha, e);
      EXPECT_LE(dt, 0.9 * spin * (1 + 1e-12)) << "alpha " << alpha << " e " << e;
      // The largest step of this form: one step fewer per record would exceed the target.
      if (dt < campaign.time_step.max) {
        const double coarser = record_time / static_cast<double>(run.record_interval - 1);
        EXPECT_GT(coarser, 0.9 * spin);
      }
    }
    // Same simulated times of the records, same shear time to within one step.
    EXPECT_NEAR(run.record_interval * dt, record_time, 1e-15 * record_time);
    if (run.kind == RunKind::shear) {
      EXPECT_LE(std::abs(run.steps * dt - shear_time), dt);
    } else {
      EXPECT_LE(std::abs(run.steps * dt - written.relaxation_steps * campaign.time_step.max), dt);
    }
    if (dt < campaign.time_step.max) ++smaller;
  }
  EXPECT_GT(smaller, 0u);
  // No run of a stable campaign is above its spin bound, so nothing to warn about.
  EXPECT_TRUE(spin_unstable_groups(campaign).empty());
  EXPECT_FALSE(spin_unstable_groups(parse(campaign_with_time_step({"time_step: 8.9e-6"}))).empty());
}

TEST(TimeStepPolicy, RelaxationIsSharedOnlyByRunsAtItsTimeStep) {
  const Campaign campaign = parse(campaign_with_time_step(stable_lines));
  const RunPlan plan = plan_runs(campaign);
  for (const PlannedRun& run : plan.runs) {
    if (run.kind != RunKind::shear) continue;
    const PlannedRun& relaxation = plan.runs.at(run.relaxation_index);
    EXPECT_EQ(relaxation.kind, RunKind::relaxation);
    EXPECT_EQ(relaxation.scene.time_step, run.scene.time_step);
    EXPECT_EQ(relaxation.scene.shape.alpha, run.scene.shape.alpha);
    EXPECT_EQ(relaxation.scene.restitution, run.scene.restitution);
  }
  // e = 0.2 frictional runs need their own relaxation at their smaller step: more relaxations
  // than the fixed policy's 2 sizes x 2 alpha x 2 e = 8.
  EXPECT_GT(plan.relaxation_count, 8u);
  EXPECT_EQ(plan.shear_count(), 2u * 2u * 2u * 2u * 2u);
}

TEST(TimeStepPolicy, BadPolicyNamesTheKey) {
  const std::string message =
      error_of(campaign_with_time_step({"time_step:", "  max: 8.9e-6", "  policy: adaptive"}));
  EXPECT_NE(message.find("test.yaml:10:"), std::string::npos) << message;
  EXPECT_NE(message.find("time_step.policy"), std::string::npos) << message;
  EXPECT_NE(message.find("fixed or stable"), std::string::npos) << message;
  const std::string safety = error_of(campaign_with_time_step(
      {"time_step:", "  max: 8.9e-6", "  policy: stable", "  safety: 1.5"}));
  EXPECT_NE(safety.find("time_step.safety"), std::string::npos) << safety;
}

// `grid:` as a list of products: the runs are their union, each run once, whatever the order.
TEST(SeveralGrids, RunsAreTheUnionOfTheProducts) {
  const std::vector<std::string> base = valid_lines();
  std::vector<std::string> lines(base.begin(), base.begin() + 13);
  for (const char* line : {"grid:", "  - sizes: [[20, 8]]", "    alpha: [0.05]",
                           "    shear_rate: [1, 10]", "    friction: [0]", "    restitution: [0.4]",
                           "  - sizes: [[20, 8]]", "    alpha: [0.05, 0.07]", "    shear_rate: [1]",
                           "    friction: [0, 0.1]", "    restitution: [0.4]"})
    lines.push_back(line);
  const Campaign campaign = parse(join(lines));
  ASSERT_EQ(campaign.grids.size(), 2u);
  const RunPlan plan = plan_runs(campaign);
  // grid[0]: (0.05; rates 1, 10; mu 0) = 2 runs; grid[1]: (0.05, 0.07; rate 1; mu 0, 0.1) = 4;
  // shared: (0.05, 1, 0) -> 5 shear runs; relaxations (0.05) and (0.07).
  EXPECT_EQ(plan.shear_count(), 5u);
  EXPECT_EQ(plan.relaxation_count, 2u);
  std::set<std::string> ids;
  for (const PlannedRun& run : plan.runs) EXPECT_TRUE(ids.insert(run.id).second);

  // The same union written in the other order is the same plan.
  std::vector<std::string> swapped(lines.begin(), lines.begin() + 14);
  swapped.insert(swapped.end(), lines.begin() + 19, lines.end());
  swapped.insert(swapped.end(), lines.begin() + 14, lines.begin() + 19);
  const RunPlan again = plan_runs(parse(join(swapped)));
  ASSERT_EQ(again.runs.size(), plan.runs.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) EXPECT_EQ(again.runs[i].id, plan.runs[i].id);

  // An error inside the second grid names it.
  lines.at(lines.size() - 2) = "    friction: [-1]";
  const std::string message = error_of(join(lines));
  EXPECT_NE(message.find("grid[1].friction[0]"), std::string::npos) << message;
}

}  // namespace
}  // namespace orowan::engine
