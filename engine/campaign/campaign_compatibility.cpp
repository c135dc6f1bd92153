#include "engine/campaign/campaign_compatibility.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>

namespace orowan::engine {
namespace {

std::string show(double value) {
  return fmt::format("{}", value);
}
std::string show(long value) {
  return fmt::format("{}", value);
}
std::string show(const std::string& value) {
  return fmt::format("'{}'", value);
}
std::string show(const std::array<int, 2>& size) {
  return fmt::format("[{}, {}]", size[0], size[1]);
}
std::string show(const TimeStep& time_step) {
  if (time_step.policy == TimeStepPolicy::fixed) return fmt::format("{}", time_step.max);
  return fmt::format("{{max: {}, policy: stable, safety: {}}}", time_step.max, time_step.safety);
}
std::string show(const std::optional<long>& snapshot_interval) {
  if (!snapshot_interval) return "none (no snapshots)";
  return fmt::format("{}", *snapshot_interval);
}
std::string show(const std::optional<AdaptiveStop>& stop) {
  if (!stop) return "none (fixed-length runs)";
  return fmt::format(
      "{{target_relative_error: {}, min_strain: {}, check_interval: {}, window_fraction: {}}}",
      stop->target_relative_error, stop->min_strain, stop->check_interval, stop->window_fraction);
}

// Collects the first difference of the fixed parameters (a different campaign).
class FixedParameters {
 public:
  template <typename T>
  void compare(const char* key, const T& stored, const T& requested) {
    if (difference_ || stored == requested) return;
    difference_ =
        fmt::format("{}: the store holds {}, the file says {}", key, show(stored), show(requested));
  }
  const std::optional<std::string>& difference() const { return difference_; }

 private:
  std::optional<std::string> difference_;
};

// One grid list: values of the store missing from the file, and values the file adds.
struct ListChange {
  std::string missing;
  std::string added;
};

template <typename T>
ListChange compare_list(const std::vector<T>& stored, const std::vector<T>& requested) {
  const auto holds = [](const std::vector<T>& list, const T& value) {
    return std::find(list.begin(), list.end(), value) != list.end();
  };
  ListChange change;
  for (const T& value : stored) {
    if (!holds(requested, value))
      change.missing += (change.missing.empty() ? "" : ", ") + show(value);
  }
  for (const T& value : requested) {
    if (!holds(stored, value)) change.added += (change.added.empty() ? "" : ", ") + show(value);
  }
  return change;
}

}  // namespace

const char* to_string(CampaignRelation relation) {
  switch (relation) {
    case CampaignRelation::same:
      return "same";
    case CampaignRelation::extension:
      return "extension";
    case CampaignRelation::foreign:
      return "foreign";
  }
  return "foreign";
}

CampaignComparison compare_campaigns(const Campaign& stored, const Campaign& requested) {
  FixedParameters fixed;
  fixed.compare("name", stored.name, requested.name);
  fixed.compare("material.density", stored.material.density, requested.material.density);
  fixed.compare("material.diameter", stored.material.diameter, requested.material.diameter);
  fixed.compare("material.youngs_modulus", stored.material.youngs_modulus,
                requested.material.youngs_modulus);
  fixed.compare("material.poisson_ratio", stored.material.poisson_ratio,
                requested.material.poisson_ratio);
  fixed.compare("time_step", stored.time_step, requested.time_step);
  fixed.compare("protocol.relaxation_steps", stored.protocol.relaxation_steps,
                requested.protocol.relaxation_steps);
  fixed.compare("protocol.shear_steps", stored.protocol.shear_steps,
                requested.protocol.shear_steps);
  fixed.compare("protocol.record_interval", stored.protocol.record_interval,
                requested.protocol.record_interval);
  fixed.compare("protocol.checkpoint_interval", stored.protocol.checkpoint_interval,
                requested.protocol.checkpoint_interval);
  // Where runs stop is part of their results: another rule is another campaign.
  fixed.compare("protocol.adaptive_stop", stored.protocol.adaptive_stop,
                requested.protocol.adaptive_stop);
  // The snapshots a store holds are laid out by their interval when it is created.
  fixed.compare("protocol.snapshot_interval", stored.protocol.snapshot_interval,
                requested.protocol.snapshot_interval);
  if (fixed.difference()) {
    return {CampaignRelation::foreign,
            *fixed.difference() + " (only new grid values may be added to a stored campaign)"};
  }

  if (requested.grids.size() < stored.grids.size()) {
    return {CampaignRelation::foreign,
            fmt::format("grid: the store holds {} grids, the file {} (a stored campaign may only "
                        "gain grid values or grids)",
                        stored.grids.size(), requested.grids.size())};
  }
  const bool one_grid = stored.grids.size() == 1 && requested.grids.size() == 1;
  std::vector<std::pair<std::string, ListChange>> lists;
  for (std::size_t g = 0; g < stored.grids.size(); ++g) {
    const Grid& a = stored.grids[g];
    const Grid& b = requested.grids[g];
    const std::string key = one_grid ? "grid" : fmt::format("grid[{}]", g);
    lists.emplace_back(key + ".sizes", compare_list(a.sizes, b.sizes));
    lists.emplace_back(key + ".alpha", compare_list(a.alpha, b.alpha));
    lists.emplace_back(key + ".shear_rate", compare_list(a.shear_rate, b.shear_rate));
    lists.emplace_back(key + ".friction", compare_list(a.friction, b.friction));
    lists.emplace_back(key + ".restitution", compare_list(a.restitution, b.restitution));
  }
  for (std::size_t g = stored.grids.size(); g < requested.grids.size(); ++g) {
    lists.emplace_back(fmt::format("grid[{}]", g),
                       ListChange{.missing = "", .added = "a new grid"});
  }
  std::string added;
  for (const auto& [key, change] : lists) {
    if (!change.missing.empty()) {
      return {CampaignRelation::foreign,
              fmt::format("{}: the store holds runs at {}, which the file drops (a stored "
                          "campaign may only gain grid values)",
                          key, change.missing)};
    }
    if (!change.added.empty()) {
      added += fmt::format("{}{} + {}", added.empty() ? "" : "; ", key, change.added);
    }
  }
  if (added.empty()) return {CampaignRelation::same, ""};
  return {CampaignRelation::extension, added};
}

CampaignComparison compare_with_stored(const std::string& stored_yaml,
                                       const std::string& stored_source, const Campaign& requested,
                                       bool allow_unstable_time_step) {
  try {
    return compare_campaigns(parse_campaign(stored_yaml, stored_source, allow_unstable_time_step),
                             requested);
  } catch (const CampaignError& error) {
    return {CampaignRelation::foreign,
            fmt::format("the store's campaign no longer reads as a campaign: {}", error.what())};
  }
}

std::vector<std::size_t> runs_not_in(const RunPlan& stored, const RunPlan& requested) {
  std::set<std::string> stored_ids;
  for (const PlannedRun& run : stored.runs) stored_ids.insert(run.id);
  std::vector<std::size_t> added;
  for (std::size_t i = 0; i < requested.runs.size(); ++i) {
    if (!stored_ids.contains(requested.runs[i].id)) added.push_back(i);
  }
  return added;
}

}  // namespace orowan::engine
