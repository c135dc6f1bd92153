// Classification of a campaign file against the campaign a store already holds.

#include "engine/campaign/campaign_compatibility.hpp"

#include <gtest/gtest.h>

#include <set>

#include "campaign_text.hpp"

namespace orowan::engine {
namespace {

using testing::join;
using testing::parse;
using testing::valid_lines;
using testing::with_line;

const std::string stored_text = join(valid_lines());

CampaignComparison against_store(const std::string& requested_text) {
  return compare_with_stored(stored_text, "test.h5:/campaign/yaml", parse(requested_text));
}

TEST(CampaignCompatibility, IdenticalTextIsTheSameCampaign) {
  const CampaignComparison comparison = against_store(stored_text);
  EXPECT_EQ(comparison.relation, CampaignRelation::same);
  EXPECT_TRUE(comparison.reason.empty());
}

TEST(CampaignCompatibility, ReorderedListsCommentsAndStorePathAreTheSameCampaign) {
  std::vector<std::string> lines = valid_lines();
  lines[1] = "store: moved/test.h5  # the store was moved";
  lines[15] = "  alpha: [0.07, 0.05]";
  lines[16] = "  shear_rate: [10, 1.0]";
  EXPECT_EQ(against_store(join(lines)).relation, CampaignRelation::same);
}

TEST(CampaignCompatibility, NewGridValuesExtendTheCampaign) {
  std::vector<std::string> lines = valid_lines();
  lines[15] = "  alpha: [0.05, 0.07, 0.09]";
  lines[16] = "  shear_rate: [1, 10, 30]";
  const CampaignComparison comparison = against_store(join(lines));
  EXPECT_EQ(comparison.relation, CampaignRelation::extension);
  EXPECT_NE(comparison.reason.find("grid.alpha + 0.09"), std::string::npos) << comparison.reason;
  EXPECT_NE(comparison.reason.find("grid.shear_rate + 30"), std::string::npos) << comparison.reason;

  // The old runs keep their ids; the new plan adds exactly the runs at the new values.
  const RunPlan stored = plan_runs(parse(stored_text));
  const RunPlan extended = plan_runs(parse(join(lines)));
  const std::vector<std::size_t> added = runs_not_in(stored, extended);
  EXPECT_EQ(extended.runs.size() - added.size(), stored.runs.size());
  std::set<std::string> extended_ids;
  for (const PlannedRun& run : extended.runs) extended_ids.insert(run.id);
  for (const PlannedRun& run : stored.runs) EXPECT_TRUE(extended_ids.contains(run.id));
  // 2 sizes x 1 e: relaxations at the new alpha (2), shear runs 2 x (3 x 3 - 2 x 2) x 2 mu_p.
  std::size_t new_relaxations = 0;
  for (const std::size_t i : added) {
    const PlannedRun& run = extended.runs[i];
    if (run.kind == RunKind::relaxation) {
      ++new_relaxations;
      EXPECT_EQ(run.scene.shape.alpha, 0.09);
    } else {
      EXPECT_TRUE(run.scene.shape.alpha == 0.09 || run.shear.shear_rate == 30.0);
    }
  }
  EXPECT_EQ(new_relaxations, 2u);
  EXPECT_EQ(added.size(), 2u + 2u * (9u - 4u) * 2u);
}

TEST(CampaignCompatibility, DroppedGridValueIsForeign) {
  const CampaignComparison comparison = against_store(with_line(16, "  alpha: [0.05, 0.09]"));
  EXPECT_EQ(comparison.relation, CampaignRelation::foreign);
  EXPECT_NE(comparison.reason.find("grid.alpha"), std::string::npos) << comparison.reason;
  EXPECT_NE(comparison.reason.find("0.07"), std::string::npos) << comparison.reason;
}

TEST(CampaignCompatibility, OtherFixedParametersAreForeign) {
  const std::vector<std::tuple<int, std::string, std::string>> changes = {
      {1, "name: another", "name"},
      {4, "  density: 2000", "material.density"},
      {7, "  poisson_ratio: 0.3", "material.poisson_ratio"},
      {8, "time_step: 8.0e-6", "time_step"},
      {10, "  relaxation_steps: 2000", "protocol.relaxation_steps"},
      {11, "  shear_steps: 3000", "protocol.shear_steps"},
      {12, "  record_interval: 50", "protocol.record_interval"},
      {13, "  checkpoint_interval: 1000", "protocol.checkpoint_interval"},
  };
  for (const auto& [line, replacement, key] : changes) {
    const CampaignComparison comparison = against_store(with_line(line, replacement));
    EXPECT_EQ(comparison.relation, CampaignRelation::foreign) << replacement;
    EXPECT_EQ(comparison.reason.rfind(key + ":", 0), 0u) << comparison.reason;
  }
}

TEST(CampaignCompatibility, ForeignEvenWhenValuesAreAddedToo) {
  std::vector<std::string> lines = valid_lines();
  lines[7] = "time_step: 8.0e-6";
  lines[15] = "  alpha: [0.05, 0.07, 0.09]";
  EXPECT_EQ(against_store(join(lines)).relation, CampaignRelation::foreign);
}

TEST(CampaignCompatibility, UnreadableStoredCampaignIsForeign) {
  const CampaignComparison comparison =
      compare_with_stored("not: a campaign\n", "test.h5:/campaign/yaml", parse(stored_text));
  EXPECT_EQ(comparison.relation, CampaignRelation::foreign);
  EXPECT_NE(comparison.reason.find("test.h5:/campaign/yaml"), std::string::npos)
      << comparison.reason;
}

// A store made with --allow-unstable-time-step resumes only under the same licence.
TEST(CampaignCompatibility, UnstableTimeStepNeedsTheSameLicence) {
  const std::string unstable = with_line(8, "time_step: 3.0e-5");
  const Campaign requested = parse_campaign(unstable, "test.yaml", true);
  EXPECT_EQ(compare_with_stored(unstable, "s.h5:/campaign/yaml", requested).relation,
            CampaignRelation::foreign);
  EXPECT_EQ(compare_with_stored(unstable, "s.h5:/campaign/yaml", requested, true).relation,
            CampaignRelation::same);
}

}  // namespace
}  // namespace orowan::engine
