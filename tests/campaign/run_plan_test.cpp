// The plan of a campaign: the full product of the grid, one relaxation per (size, alpha, e)
// shared by its shear runs, relaxations first, stable run ids.

#include "engine/campaign/run_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "campaign_text.hpp"
#include "engine/campaign/run_identity.hpp"

namespace orowan::engine {
namespace {

using testing::join;
using testing::parse;
using testing::valid_lines;
using testing::with_line;

std::string campaign_path(const char* name) {
  return std::string(OROWAN_CAMPAIGNS_DIR) + "/" + name;
}

std::set<std::string> ids_of(const RunPlan& plan) {
  std::set<std::string> ids;
  for (const PlannedRun& run : plan.runs) ids.insert(run.id);
  return ids;
}

// The study's grid as the study states it: 4 x 4 x 13 x 6 x 4 = 4992 shear runs and
// 4 x 4 x 4 = 64 relaxations.
TEST(RunPlan, PaperCampaignIsTheIssuesGrid) {
  const Campaign paper = load_campaign(campaign_path("paper.yaml"));
  const std::vector<std::array<int, 2>> sizes = {{100, 40}, {200, 40}, {400, 40}, {100, 80}};
  EXPECT_EQ(paper.grids[0].sizes, sizes);
  EXPECT_EQ(paper.grids[0].alpha, (std::vector<double>{0.03, 0.05, 0.07, 0.09}));
  EXPECT_EQ(paper.grids[0].shear_rate, (std::vector<double>{0.003, 0.005, 0.01, 0.02, 0.03, 0.05,
                                                            0.1, 0.2, 0.3, 0.5, 1, 2, 3}));
  EXPECT_EQ(paper.grids[0].friction, (std::vector<double>{0, 1e-4, 1e-3, 1e-2, 0.1, 0.3}));
  EXPECT_EQ(paper.grids[0].restitution, (std::vector<double>{0.2, 0.4, 0.6, 0.8}));
  EXPECT_EQ(paper.time_step.max, 8.9e-6);
  EXPECT_EQ(paper.protocol.relaxation_steps, 1000000);
  EXPECT_EQ(paper.protocol.shear_steps, 11235956);

  const RunPlan plan = plan_runs(paper);
  EXPECT_EQ(plan.shear_count(), 4992u);
  EXPECT_EQ(plan.relaxation_count, 64u);
  EXPECT_EQ(plan.runs.size(), 5056u);
  EXPECT_EQ(ids_of(plan).size(), plan.runs.size());
}

TEST(RunPlan, RelaxationsComeFirst) {
  const RunPlan plan = plan_runs(load_campaign(campaign_path("paper.yaml")));
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    EXPECT_EQ(plan.runs[i].kind, i < plan.relaxation_count ? RunKind::relaxation : RunKind::shear)
        << i;
  }
}

// Every shear run points at the relaxation of its own (size, alpha, e) and material and time
// step; each relaxation serves exactly shear_rates x frictions runs.
TEST(RunPlan, ShearRunsReferenceTheirRelaxation) {
  const Campaign campaign = load_campaign(campaign_path("paper.yaml"));
  const RunPlan plan = plan_runs(campaign);
  std::map<std::size_t, std::size_t> served;
  for (std::size_t i = plan.relaxation_count; i < plan.runs.size(); ++i) {
    const PlannedRun& shear = plan.runs[i];
    ASSERT_LT(shear.relaxation_index, plan.relaxation_count);
    const PlannedRun& relaxation = plan.runs[shear.relaxation_index];
    ASSERT_EQ(relaxation.kind, RunKind::relaxation);
    EXPECT_EQ(shear.scene.shape.cells_x, relaxation.scene.shape.cells_x);
    EXPECT_EQ(shear.scene.shape.rows, relaxation.scene.shape.rows);
    EXPECT_EQ(shear.scene.shape.alpha, relaxation.scene.shape.alpha);
    EXPECT_EQ(shear.scene.restitution, relaxation.scene.restitution);
    EXPECT_EQ(shear.scene.time_step, relaxation.scene.time_step);
    EXPECT_EQ(shear.scene.material.youngs_modulus, relaxation.scene.material.youngs_modulus);
    ++served[shear.relaxation_index];
  }
  EXPECT_EQ(served.size(), plan.relaxation_count);
  for (const auto& [relaxation, count] : served) {
    EXPECT_EQ(count, campaign.grids[0].shear_rate.size() * campaign.grids[0].friction.size());
  }
  for (std::size_t r = 0; r < plan.relaxation_count; ++r) {
    EXPECT_EQ(plan.runs[r].relaxation_index, r);
  }
}

// The shear runs are exactly the product of the grid, each combination once, with the
// protocol's step counts.
TEST(RunPlan, ShearRunsAreTheFullProduct) {
  const Campaign campaign = parse(join(valid_lines()));
  const RunPlan plan = plan_runs(campaign);
  using Combination = std::tuple<int, int, double, double, double, double>;
  std::set<Combination> planned;
  for (std::size_t i = plan.relaxation_count; i < plan.runs.size(); ++i) {
    const PlannedRun& run = plan.runs[i];
    EXPECT_EQ(run.steps, campaign.protocol.shear_steps);
    EXPECT_EQ(run.record_interval, campaign.protocol.record_interval);
    EXPECT_EQ(run.checkpoint_interval, campaign.protocol.checkpoint_interval);
    planned.insert({run.scene.shape.cells_x, run.scene.shape.rows, run.scene.shape.alpha,
                    run.scene.restitution, run.shear.shear_rate, run.shear.friction});
  }
  std::set<Combination> expected;
  for (const auto& size : campaign.grids[0].sizes)
    for (const double alpha : campaign.grids[0].alpha)
      for (const double e : campaign.grids[0].restitution)
        for (const double rate : campaign.grids[0].shear_rate)
          for (const double mu : campaign.grids[0].friction)
            expected.insert({size[0], size[1], alpha, e, rate, mu});
  EXPECT_EQ(planned, expected);
  EXPECT_EQ(plan.shear_count(), expected.size());
  for (std::size_t r = 0; r < plan.relaxation_count; ++r) {
    EXPECT_EQ(plan.runs[r].steps, campaign.protocol.relaxation_steps);
    EXPECT_EQ(plan.runs[r].shear.friction, 0.0);
  }
}

// Published FNV-1a 64 test vectors (Fowler/Noll/Vo reference, test suite of fnv-0.x).
TEST(RunIdentity, Fnv1a64TestVectors) {
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(hex_digest(0xaf63dc4c8601ec8cULL), "af63dc4c8601ec8c");
  EXPECT_EQ(hex_digest(0x1ULL), "0000000000000001");
}

TEST(RunIdentity, IdsAreSixteenHexDigits) {
  const RunPlan plan = plan_runs(parse(join(valid_lines())));
  for (const PlannedRun& run : plan.runs) {
    ASSERT_EQ(run.id.size(), 16u);
    EXPECT_TRUE(std::all_of(run.id.begin(), run.id.end(), [](char c) {
      return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    })) << run.id;
  }
}

// Reordering every grid list (and changing comments, store and name) changes no id, and
// not even the order of the plan.
TEST(RunIdentity, IndependentOfTheOrderOfGridLists) {
  std::vector<std::string> lines = valid_lines();
  lines[0] = "name: other   # renamed";
  lines[1] = "store: elsewhere/other.h5";
  lines[14] = "  sizes: [[24, 8], [20, 8]]";
  lines[15] = "  alpha: [0.07, 0.05]";
  lines[16] = "  shear_rate: [10, 1]";
  lines[17] = "  friction: [0.1, 0]";
  const RunPlan original = plan_runs(parse(join(valid_lines())));
  const RunPlan reordered = plan_runs(parse(join(lines)));
  ASSERT_EQ(original.runs.size(), reordered.runs.size());
  for (std::size_t i = 0; i < original.runs.size(); ++i) {
    EXPECT_EQ(original.runs[i].id, reordered.runs[i].id) << i;
    EXPECT_EQ(original.runs[i].relaxation_index, reordered.runs[i].relaxation_index) << i;
  }
}

// Any input a result depends on changes every id it enters; the checkpoint interval does
// not enter (resumed runs end bit-identical).
TEST(RunIdentity, DiffersForDifferentParameters) {
  const std::set<std::string> original = ids_of(plan_runs(parse(join(valid_lines()))));
  const auto disjoint = [&original](int line, const std::string& replacement) {
    const std::set<std::string> changed = ids_of(plan_runs(parse(with_line(line, replacement))));
    std::vector<std::string> common;
    std::set_intersection(original.begin(), original.end(), changed.begin(), changed.end(),
                          std::back_inserter(common));
    return common.empty();
  };
  EXPECT_TRUE(disjoint(4, "  density: 1001"));
  EXPECT_TRUE(disjoint(5, "  diameter: 1.1e-3"));
  EXPECT_TRUE(disjoint(6, "  youngs_modulus: 2.0e6"));
  EXPECT_TRUE(disjoint(7, "  poisson_ratio: 0.3"));
  EXPECT_TRUE(disjoint(8, "time_step: 8.8e-6"));
  EXPECT_TRUE(disjoint(10, "  relaxation_steps: 1001"));

  const std::set<std::string> same_checkpoints =
      ids_of(plan_runs(parse(with_line(13, "  checkpoint_interval: 700"))));
  EXPECT_EQ(same_checkpoints, original);
}

TEST(RunIdentity, ShearProtocolChangesShearIdsOnly) {
  const RunPlan original = plan_runs(parse(join(valid_lines())));
  for (const auto& [line, replacement] :
       {std::pair{11, "  shear_steps: 2001"}, std::pair{12, "  record_interval: 200"}}) {
    const RunPlan changed = plan_runs(parse(with_line(line, replacement)));
    ASSERT_EQ(changed.runs.size(), original.runs.size());
    for (std::size_t i = 0; i < original.runs.size(); ++i) {
      if (i < original.relaxation_count) {
        EXPECT_EQ(changed.runs[i].id, original.runs[i].id) << replacement;
      } else {
        EXPECT_NE(changed.runs[i].id, original.runs[i].id) << replacement;
      }
    }
  }
}

// A relaxation does not depend on mu_p or the shear rate: campaigns that differ only there
// share their relaxations' ids; the shear runs of a value both hold keep their ids too.
TEST(RunIdentity, SharedRunsKeepTheirIdsAcrossCampaigns) {
  const RunPlan original = plan_runs(parse(join(valid_lines())));
  const RunPlan other = plan_runs(parse(with_line(18, "  friction: [0.3, 0.1]")));
  for (std::size_t r = 0; r < original.relaxation_count; ++r) {
    EXPECT_EQ(original.runs[r].id, other.runs[r].id);
  }
  std::map<std::tuple<int, int, double, double, double, double>, std::string> by_parameters;
  for (const PlannedRun& run : original.runs) {
    by_parameters[{run.scene.shape.cells_x, run.scene.shape.rows, run.scene.shape.alpha,
                   run.scene.restitution, run.shear.shear_rate, run.shear.friction}] = run.id;
  }
  std::size_t shared = 0;
  for (const PlannedRun& run : other.runs) {
    if (run.kind != RunKind::shear || run.shear.friction != 0.1) continue;
    ++shared;
    EXPECT_EQ(run.id,
              (by_parameters[{run.scene.shape.cells_x, run.scene.shape.rows, run.scene.shape.alpha,
                              run.scene.restitution, run.shear.shear_rate, run.shear.friction}]));
  }
  EXPECT_EQ(shared, 2u * 2u * 1u * 2u);  // sizes x alpha x e x shear rates at mu_p = 0.1
}

TEST(RunIdentity, CampaignHashIgnoresOrderButNotValues) {
  const Campaign original = parse(join(valid_lines()));
  EXPECT_EQ(campaign_hash(original), campaign_hash(parse(with_line(16, "  alpha: [0.07, 0.05]"))));
  EXPECT_NE(campaign_hash(original), campaign_hash(parse(with_line(16, "  alpha: [0.05, 0.08]"))));
  EXPECT_NE(campaign_hash(original), campaign_hash(parse(with_line(1, "name: other"))));
}

}  // namespace
}  // namespace orowan::engine
