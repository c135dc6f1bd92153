// protocol.adaptive_stop (engine/campaign/campaign.hpp): parsed and validated with errors that
// point at the offending text, part of the shear runs' identity and of the campaign's, so
// that a store made with other stopping settings (or none) is never silently resumed. Line
// and column numbers are computed from the test's own text (campaign_text.hpp).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "campaign_text.hpp"
#include "engine/campaign/campaign_compatibility.hpp"
#include "engine/campaign/cost_model.hpp"
#include "engine/campaign/run_identity.hpp"
#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {
namespace {

using testing::error_of;
using testing::join;
using testing::parse;
using testing::valid_lines;

// The valid campaign with an adaptive_stop block after checkpoint_interval (line 13): its keys
// are lines 15-18, in the order of `values`.
std::vector<std::string> adaptive_lines(const std::vector<std::string>& values = {"0.02", "2.0",
                                                                                  "500", "0.5"}) {
  std::vector<std::string> lines = valid_lines();
  const std::vector<std::string> block = {
      "  adaptive_stop:",                            // 14
      "    target_relative_error: " + values.at(0),  // 15
      "    min_strain: " + values.at(1),             // 16
      "    check_interval: " + values.at(2),         // 17
      "    window_fraction: " + values.at(3),        // 18
  };
  lines.insert(lines.begin() + 13, block.begin(), block.end());
  return lines;
}

// Line `line` (1-based) of the adaptive campaign replaced; the error must start at `token`.
void expect_error_at(int line, const std::string& replacement, const std::string& token,
                     const std::string& key, const std::string& expected) {
  std::vector<std::string> lines = adaptive_lines();
  lines.at(static_cast<std::size_t>(line - 1)) = replacement;
  const std::size_t column = replacement.find(token);
  ASSERT_NE(column, std::string::npos) << token;
  const std::string message = error_of(join(lines));
  const std::string prefix = fmt::format("test.yaml:{}:{}: {}: ", line, column + 1, key);
  EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_NE(message.find(expected), std::string::npos) << message;
}

TEST(AdaptiveStop, AbsentMeansFixedLengthRuns) {
  const Campaign campaign = parse(join(valid_lines()));
  EXPECT_FALSE(campaign.protocol.adaptive_stop.has_value());
  for (const PlannedRun& run : plan_runs(campaign).runs) EXPECT_FALSE(run.adaptive_stop);
}

TEST(AdaptiveStop, ParsesIntoTheProtocolAndEveryShearRun) {
  const Campaign campaign = parse(join(adaptive_lines()));
  ASSERT_TRUE(campaign.protocol.adaptive_stop.has_value());
  const AdaptiveStop& stop = *campaign.protocol.adaptive_stop;
  EXPECT_EQ(stop.target_relative_error, 0.02);
  EXPECT_EQ(stop.min_strain, 2.0);
  EXPECT_EQ(stop.check_interval, 500);
  EXPECT_EQ(stop.window_fraction, 0.5);
  const RunPlan plan = plan_runs(campaign);
  for (const PlannedRun& run : plan.runs) {
    EXPECT_EQ(run.adaptive_stop.has_value(), run.kind == RunKind::shear) << run.id;
    if (run.adaptive_stop) {
      EXPECT_EQ(*run.adaptive_stop, stop);
    }
  }
}

TEST(AdaptiveStop, OutOfRangeValuesNameTheirKeyAndPosition) {
  const std::string key = "protocol.adaptive_stop.";
  expect_error_at(15, "    target_relative_error: 0", "0", key + "target_relative_error",
                  "must be in (0, 1)");
  expect_error_at(15, "    target_relative_error: 1", "1", key + "target_relative_error",
                  "must be in (0, 1)");
  expect_error_at(16, "    min_strain: -1", "-1", key + "min_strain", "must be >= 0");
  // record_interval is 100 (line 12): checks must fall on recorded steps.
  expect_error_at(17, "    check_interval: 250", "250", key + "check_interval",
                  "must be a positive multiple of protocol.record_interval = 100");
  expect_error_at(17, "    check_interval: 0", "0", key + "check_interval", "positive multiple");
  expect_error_at(18, "    window_fraction: 0", "0", key + "window_fraction", "must be in (0, 1]");
  expect_error_at(18, "    window_fraction: 1.5", "1.5", key + "window_fraction",
                  "must be in (0, 1]");
  expect_error_at(15, "    target_relative_error: \"2%\"", "\"2%\"", key + "target_relative_error",
                  "expected a number");
}

TEST(AdaptiveStop, UnknownMissingAndMisplacedKeys) {
  expect_error_at(16, "    min_stran: 2.0", "min_stran", "protocol.adaptive_stop.min_stran",
                  "unknown key: expected one of target_relative_error, min_strain");
  // A misspelt adaptive_stop is an unknown protocol key, and the message offers the right one.
  expect_error_at(14, "  adaptive_stp:", "adaptive_stp", "protocol.adaptive_stp", "adaptive_stop");

  std::vector<std::string> lines = adaptive_lines();
  lines.erase(lines.begin() + 17);  // window_fraction
  const std::string message = error_of(join(lines));
  EXPECT_EQ(message.rfind("test.yaml:15:5: protocol.adaptive_stop.window_fraction: missing", 0), 0u)
      << message;

  lines = adaptive_lines();
  lines.erase(lines.begin() + 14, lines.begin() + 18);
  lines[13] = "  adaptive_stop: 0.02";
  const std::string scalar = error_of(join(lines));
  EXPECT_EQ(scalar.rfind("test.yaml:14:18: protocol.adaptive_stop: 0.02: expected a map", 0), 0u)
      << scalar;
}

TEST(AdaptiveStop, FixedLengthRunsKeepTheirIds) {
  // The identity text of a fixed-length run does not mention adaptive stopping at all, so its
  // id is the one it had before the setting existed; relaxations do not depend on it.
  const RunPlan fixed = plan_runs(parse(join(valid_lines())));
  const RunPlan adaptive = plan_runs(parse(join(adaptive_lines())));
  ASSERT_EQ(fixed.runs.size(), adaptive.runs.size());
  for (std::size_t i = 0; i < fixed.runs.size(); ++i) {
    const PlannedRun& run = fixed.runs[i];
    const std::string text =
        run.kind == RunKind::shear
            ? shear_identity_text(run.scene, run.shear, parse(join(valid_lines())).protocol)
            : relaxation_identity_text(run.scene, Protocol{});
    EXPECT_EQ(text.find("adaptive"), std::string::npos);
    if (run.kind == RunKind::relaxation) {
      EXPECT_EQ(run.id, adaptive.runs[i].id);
    } else {
      EXPECT_NE(run.id, adaptive.runs[i].id);
    }
  }
}

TEST(AdaptiveStop, EverySettingChangesTheShearIdsAndTheCampaignHash) {
  const Campaign base = parse(join(adaptive_lines()));
  const RunPlan base_plan = plan_runs(base);
  const std::vector<std::vector<std::string>> variants = {
      {"0.01", "2.0", "500", "0.5"},
      {"0.02", "3.0", "500", "0.5"},
      {"0.02", "2.0", "1000", "0.5"},
      {"0.02", "2.0", "500", "0.2"},
  };
  std::set<std::string> hashes = {campaign_hash(base), campaign_hash(parse(join(valid_lines())))};
  for (const auto& values : variants) {
    const Campaign other = parse(join(adaptive_lines(values)));
    hashes.insert(campaign_hash(other));
    const RunPlan plan = plan_runs(other);
    for (std::size_t i = base_plan.relaxation_count; i < plan.runs.size(); ++i) {
      EXPECT_NE(plan.runs[i].id, base_plan.runs[i].id) << values[0] << values[1] << values[2];
    }
  }
  EXPECT_EQ(hashes.size(), variants.size() + 2);
}

TEST(AdaptiveStop, AnotherRuleIsAForeignCampaign) {
  const std::string fixed = join(valid_lines());
  const std::string adaptive = join(adaptive_lines());
  const auto compare = [](const std::string& stored, const std::string& requested) {
    return compare_with_stored(stored, "test.h5:/campaign/yaml", parse(requested));
  };
  EXPECT_EQ(compare(adaptive, adaptive).relation, CampaignRelation::same);
  for (const auto& [stored, requested] : std::vector<std::pair<std::string, std::string>>{
           {fixed, adaptive},
           {adaptive, fixed},
           {adaptive, join(adaptive_lines({"0.01", "2.0", "500", "0.5"}))}}) {
    const CampaignComparison comparison = compare(stored, requested);
    EXPECT_EQ(comparison.relation, CampaignRelation::foreign);
    EXPECT_EQ(comparison.reason.rfind("protocol.adaptive_stop: the store holds ", 0), 0u)
        << comparison.reason;
  }
  EXPECT_NE(compare(adaptive, join(adaptive_lines({"0.01", "2.0", "500", "0.5"})))
                .reason.find("target_relative_error: 0.02"),
            std::string::npos);
}

TEST(AdaptiveStop, ShippedAdaptiveCampaignFitsItsBudget) {
  // campaigns/adaptive.yaml (bench/adaptive_stopping.md) is run once adaptive and once at
  // fixed length: together under ~15 core-minutes, i.e. each at most 7.5 at full length.
  const Campaign campaign = load_campaign(std::string(OROWAN_CAMPAIGNS_DIR) + "/adaptive.yaml");
  ASSERT_TRUE(campaign.protocol.adaptive_stop.has_value());
  double core_seconds = 0.0;
  for (const PlannedRun& run : plan_runs(campaign).runs) core_seconds += run.estimated_cost;
  EXPECT_LT(core_seconds, 7.5 * 60.0);
  // The minimum strain leaves room to stop: reached before a third of the slowest run.
  const double slowest =
      *std::min_element(campaign.grids[0].shear_rate.begin(), campaign.grids[0].shear_rate.end());
  const double final_strain =
      slowest * static_cast<double>(campaign.protocol.shear_steps) * campaign.time_step.max;
  EXPECT_LT(campaign.protocol.adaptive_stop->min_strain, final_strain / 3.0);
}

}  // namespace
}  // namespace orowan::engine
