// The identities of every shipped campaign, as main computed them before the campaign keys
// became one table per section (engine/campaign/campaign_keys.hpp): a change of a table that
// moves a key in or out of an identity text, renames it or reorders it changes these hashes,
// and with them the run ids of every existing store, which would then no longer resume.
// Per campaign: the store's campaign_hash, the number of planned runs and the FNV-1a hash of
// all run ids in plan order (one per line), and the /campaign attribute names a store holds.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/campaign_keys.hpp"
#include "engine/campaign/run_identity.hpp"
#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {
namespace {

struct ShippedIdentity {
  const char* file;  // relative to campaigns/
  const char* campaign_hash;
  std::size_t runs;
  const char* run_ids_hash;  // fnv1a_64 of the plan's ids, each followed by '\n'
};

// Computed with the build of main at 8f4de47 (the identities every store of them holds).
constexpr ShippedIdentity shipped_identities[] = {
    {"adaptive.yaml", "77cd1111b6c0dea7", 11, "1a289ed3cc568cf8"},
    {"demo.yaml", "b1c4e948023e9a68", 54, "1ad6b55dc45af5de"},
    {"paper-low-rate.yaml", "66a93fc3d5d88207", 8, "28a136cd9ec3771c"},
    {"paper-sizes.yaml", "613ba2124ab77fa5", 16, "b85bf9fd1487d0f4"},
    {"paper-slice-full.yaml", "c6a1cd5b46242f39", 4, "dc785157e46f42da"},
    {"paper-fast.yaml", "057b3b40a4692be8", 5080, "0ee2996e6799b4ed"},
    {"paper-slice.yaml", "ef967de4df3ecec6", 39, "26a1950ab710f7a7"},
    {"paper-stable.yaml", "097eea7637668d20", 5068, "8e1b2db711cd9652"},
    {"paper.yaml", "a75ae1414324bb28", 5056, "136363ce01edd798"},
    {"spin-audit/half.yaml", "6461125417b8039e", 29, "5f20365f7c978473"},
    {"spin-audit/low-rate-half.yaml", "73e1dc018c24e1db", 10, "8d8388358b4d688b"},
    {"spin-audit/low-rate-study.yaml", "29d9fb202a151396", 10, "81c14c78c0c9f282"},
    {"spin-audit/stable.yaml", "eaba2b6eceb16177", 29, "175cc118f906e2a4"},
    {"spin-audit/study.yaml", "ee164ffea6d36007", 29, "1018c309cdc294c4"},
    {"tiny.yaml", "a8b11e81c7758d54", 10, "b2747c1aaf1c6d60"},
    // No shipped campaign records snapshots: the engine tests' campaign that does stands in,
    // so the identity text of protocol.snapshot_interval is held too.
    {"../tests/engine/campaigns/engine_snapshots.yaml", "7eac5982f13e32ed", 5, "547eda732214c05d"},
};

TEST(ShippedIdentities, EveryShippedCampaignKeepsItsHashAndRunIds) {
  for (const ShippedIdentity& expected : shipped_identities) {
    SCOPED_TRACE(expected.file);
    const Campaign campaign =
        load_campaign(std::string(OROWAN_CAMPAIGNS_DIR) + "/" + expected.file);
    EXPECT_EQ(campaign_hash(campaign), expected.campaign_hash);
    const RunPlan plan = plan_runs(campaign);
    EXPECT_EQ(plan.runs.size(), expected.runs);
    std::string ids;
    for (const PlannedRun& run : plan.runs) ids += run.id + "\n";
    EXPECT_EQ(hex_digest(fnv1a_64(ids)), expected.run_ids_hash);
  }
}

// The campaigns above between them set every optional key, so the test above holds the
// identity text of each: adaptive stopping, snapshots and the stable time-step policy.
TEST(ShippedIdentities, TheShippedCampaignsSetEveryOptionalKey) {
  bool adaptive = false, snapshots = false, stable = false, several_grids = false;
  for (const ShippedIdentity& expected : shipped_identities) {
    const Campaign campaign =
        load_campaign(std::string(OROWAN_CAMPAIGNS_DIR) + "/" + expected.file);
    adaptive = adaptive || campaign.protocol.adaptive_stop.has_value();
    snapshots = snapshots || campaign.protocol.snapshot_interval.has_value();
    stable = stable || campaign.time_step.policy == TimeStepPolicy::stable;
    several_grids = several_grids || campaign.grids.size() > 1;
  }
  EXPECT_TRUE(adaptive);
  EXPECT_TRUE(snapshots);
  EXPECT_TRUE(stable);
  EXPECT_TRUE(several_grids);
}

// The /campaign attributes that stores hold and readers (the reducer, python/orowan) read by
// name: the tables name each of them once, as before.
TEST(ShippedIdentities, TheTablesNameEveryCampaignAttributeOfTheStore) {
  std::multiset<std::string> names;
  const auto collect = [&](const auto& table) {
    for_each_key(table, [&](const auto& key) {
      if (key.attribute != nullptr) names.insert(key.attribute);
    });
  };
  collect(material_keys);
  collect(protocol_keys);
  collect(adaptive_stop_keys);
  const std::multiset<std::string> expected = {"density",
                                               "diameter",
                                               "youngs_modulus",
                                               "poisson_ratio",
                                               "relaxation_steps",
                                               "shear_steps",
                                               "record_interval",
                                               "checkpoint_interval",
                                               "snapshot_interval",
                                               "adaptive_target_relative_error",
                                               "adaptive_min_strain",
                                               "adaptive_check_interval",
                                               "adaptive_window_fraction"};
  EXPECT_EQ(names, expected);
}

}  // namespace
}  // namespace orowan::engine
