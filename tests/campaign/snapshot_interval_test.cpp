// protocol.snapshot_interval (engine/campaign/campaign.hpp): optional, validated with errors that
// point at the offending text, scaled by the time-step policy like record_interval (so that
// snapshots fall at the same simulated times), part of the campaign's identity only when set,
// and never of a run's (snapshots change what is kept of a run, not what it computes).
// Line and column numbers are computed from the test's own text (campaign_text.hpp).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "campaign_text.hpp"
#include "engine/campaign/campaign_compatibility.hpp"
#include "engine/campaign/run_identity.hpp"
#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {
namespace {

using testing::error_of;
using testing::join;
using testing::parse;
using testing::valid_lines;

// The valid campaign (shear_steps 2000, record_interval 100) with `snapshot_line` after
// checkpoint_interval, as line 14.
std::vector<std::string> snapshot_lines(const std::string& snapshot_line) {
  std::vector<std::string> lines = valid_lines();
  lines.insert(lines.begin() + 13, snapshot_line);
  return lines;
}

void expect_error_at(const std::string& snapshot_line, const std::string& token,
                     const std::string& expected) {
  const std::size_t column = snapshot_line.find(token);
  ASSERT_NE(column, std::string::npos) << token;
  const std::string message = error_of(join(snapshot_lines(snapshot_line)));
  const std::string prefix =
      fmt::format("test.yaml:14:{}: protocol.snapshot_interval: ", column + 1);
  EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_NE(message.find(expected), std::string::npos) << message;
}

TEST(SnapshotInterval, AbsentMeansNoSnapshots) {
  const Campaign campaign = parse(join(valid_lines()));
  EXPECT_FALSE(campaign.protocol.snapshot_interval.has_value());
  for (const PlannedRun& run : plan_runs(campaign).runs) EXPECT_EQ(run.snapshot_interval, 0);
}

TEST(SnapshotInterval, ShearRunsTakeThemRelaxationsDoNot) {
  const Campaign campaign = parse(join(snapshot_lines("  snapshot_interval: 500")));
  ASSERT_TRUE(campaign.protocol.snapshot_interval.has_value());
  EXPECT_EQ(*campaign.protocol.snapshot_interval, 500);
  for (const PlannedRun& run : plan_runs(campaign).runs) {
    EXPECT_EQ(run.snapshot_interval, run.kind == RunKind::shear ? 500 : 0) << run.id;
  }
  // The whole shear run is allowed too: one snapshot, at its last step.
  EXPECT_EQ(*parse(join(snapshot_lines("  snapshot_interval: 2000"))).protocol.snapshot_interval,
            2000);
}

TEST(SnapshotInterval, ErrorsNameTheKeyAndPointAtTheValue) {
  const std::string multiple = "must be a positive multiple of protocol.record_interval = 100";
  expect_error_at("  snapshot_interval: 250", "250", multiple);
  expect_error_at("  snapshot_interval: 0", "0", multiple);
  expect_error_at("  snapshot_interval: -100", "-100", multiple);
  expect_error_at("  snapshot_interval: 2100", "2100", "at most protocol.shear_steps = 2000");
  expect_error_at("  snapshot_interval: 100.5", "100.5", "whole number");
  expect_error_at("  snapshot_interval: [100]", "[100]", "expected");
  // A misspelt key is an unknown protocol key, and the message offers the right one.
  const std::string message = error_of(join(snapshot_lines("  snapshot_intervall: 500")));
  EXPECT_EQ(message.rfind("test.yaml:14:3: protocol.snapshot_intervall: ", 0), 0u) << message;
  EXPECT_NE(message.find("snapshot_interval"), std::string::npos) << message;
}

// Reference: the policy's definition (run_timing.hpp): every interval that is a whole number
// of record intervals stays that number of the run's own record intervals, so snapshot k
// falls at the same simulated time (k + 1) snapshot_interval max for every run.
TEST(SnapshotInterval, ScaledByTheTimeStepPolicyLikeTheRecordInterval) {
  std::vector<std::string> lines = snapshot_lines("  snapshot_interval: 500");
  lines.at(19) = "  restitution: [0.2, 0.4]";  // dt_spin < 8.9e-6 s at e = 0.2: smaller steps
  lines.at(7) = "time_step: {max: 8.9e-6, policy: stable, safety: 0.9}";
  const Campaign campaign = parse(join(lines));
  const double snapshot_time = 500 * campaign.time_step.max;
  std::size_t scaled = 0;
  for (const PlannedRun& run : plan_runs(campaign).runs) {
    if (run.kind != RunKind::shear) continue;
    EXPECT_EQ(run.snapshot_interval % run.record_interval, 0) << run.id;
    EXPECT_EQ(run.snapshot_interval / run.record_interval, 5) << run.id;
    EXPECT_NEAR(static_cast<double>(run.snapshot_interval) * run.scene.time_step, snapshot_time,
                1e-15 * snapshot_time);
    scaled += run.snapshot_interval != 500;
  }
  EXPECT_GT(scaled, 0u) << "some frictional runs at e = 0.2 take a smaller step";
}

TEST(SnapshotInterval, PartOfTheCampaignNotOfItsRuns) {
  const Campaign without = parse(join(valid_lines()));
  const Campaign with = parse(join(snapshot_lines("  snapshot_interval: 500")));
  EXPECT_NE(campaign_hash(without), campaign_hash(with));
  EXPECT_EQ(campaign_identity_text(without).find("snapshot"), std::string::npos)
      << "campaigns without snapshots keep their hashes";
  const RunPlan a = plan_runs(without), b = plan_runs(with);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) EXPECT_EQ(a.runs[i].id, b.runs[i].id);
}

TEST(SnapshotInterval, AnotherIntervalIsAnotherCampaign) {
  const std::string without = join(valid_lines());
  const std::string with = join(snapshot_lines("  snapshot_interval: 500"));
  const auto compare = [](const std::string& stored, const std::string& requested) {
    return compare_with_stored(stored, "test.h5:/campaign/yaml", parse(requested));
  };
  EXPECT_EQ(compare(with, with).relation, CampaignRelation::same);
  EXPECT_EQ(compare(without, without).relation, CampaignRelation::same);
  for (const auto& [stored, requested] :
       {std::pair{without, with}, std::pair{with, without},
        std::pair{with, join(snapshot_lines("  snapshot_interval: 1000"))}}) {
    const CampaignComparison comparison = compare(stored, requested);
    EXPECT_EQ(comparison.relation, CampaignRelation::foreign);
    EXPECT_EQ(comparison.reason.rfind("protocol.snapshot_interval:", 0), 0u) << comparison.reason;
  }
}

}  // namespace
}  // namespace orowan::engine
