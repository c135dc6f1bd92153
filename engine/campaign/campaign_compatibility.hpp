#pragma once
// Whether a campaign file may continue the campaign already held by a store.
//
//   same       the same runs: material, time step, protocol and name equal and every grid list
//              holds the same values (order, comments and layout of the file do not matter);
//   extension  as `same`, except that some grid lists hold new values: the store's runs keep
//              their ids (run_identity.hpp) and only the new runs are added;
//   foreign    anything else (another material, time step, protocol -- adaptive stopping
//              settings included, or their presence -- or name, or a grid value of the store
//              missing from the file): refuse, and say why.
// What may change is declared with each key (engine/campaign/campaign_keys.hpp: OnResume).
// The store keeps the YAML text of its campaign (/campaign/yaml); the store calls
// compare_with_stored with it before any run starts.

#include <string>
#include <vector>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {

enum class CampaignRelation { same, extension, foreign };

struct CampaignComparison {
  CampaignRelation relation = CampaignRelation::foreign;
  // foreign: what differs, naming the key and both values; extension: the values added;
  // same: empty.
  std::string reason;
};

CampaignComparison compare_campaigns(const Campaign& stored, const Campaign& requested);

// `stored_yaml` is the store's /campaign/yaml, `stored_source` names it in messages (e.g.
// "paper.h5:/campaign/yaml"). A stored text that no longer parses makes the store foreign.
// `allow_unstable_time_step` parses the stored text with the same licence as the request
// (`orowan run --allow-unstable-time-step`), so such a store can be resumed.
CampaignComparison compare_with_stored(const std::string& stored_yaml,
                                       const std::string& stored_source, const Campaign& requested,
                                       bool allow_unstable_time_step = false);

// Indices (in `requested`) of the runs whose ids `stored` does not hold: what an extension adds.
std::vector<std::size_t> runs_not_in(const RunPlan& stored, const RunPlan& requested);

const char* to_string(CampaignRelation relation);

}  // namespace orowan::engine
