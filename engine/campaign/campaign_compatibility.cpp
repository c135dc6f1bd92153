#include "engine/campaign/campaign_compatibility.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>

#include "engine/campaign/campaign_keys.hpp"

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

// A key's value as the messages show it: a nested section as "{key: value, ...}", an absent
// optional key by the table's words for it.
template <class Key, class T>
std::string show_value(const Key& key, const T& value) {
  if constexpr (Key::optional) {
    if (!value) return std::string(key.absent);
    if constexpr (Key::nested) {
      std::string shown;
      const auto& nested = *value;
      for_each_key(keys_of(std::type_identity<typename Key::Value>{}), [&](const auto& inner) {
        shown += fmt::format("{}{}: {}", shown.empty() ? "" : ", ", inner.name,
                             show_value(inner, nested.*inner.member));
      });
      return "{" + shown + "}";
    } else {
      return show(*value);
    }
  } else {
    return show(value);
  }
}

// Collects the first difference of the fixed parameters (a different campaign).
class FixedParameters {
 public:
  template <typename T>
  void compare(const std::string& key, const T& stored, const T& requested) {
    if (difference_ || stored == requested) return;
    difference_ =
        fmt::format("{}: the store holds {}, the file says {}", key, show(stored), show(requested));
  }
  // Every key of `table` that the table holds fixed on resume, as "<section>.<key>".
  template <class Table, class Section>
  void compare_keys(std::string_view section_name, const Table& table, const Section& stored,
                    const Section& requested) {
    for_each_key(table, [&](const auto& key) {
      if (difference_ || key.on_resume != OnResume::fixed) return;
      const auto& a = stored.*key.member;
      const auto& b = requested.*key.member;
      if (a == b) return;
      difference_ = fmt::format("{}.{}: the store holds {}, the file says {}", section_name,
                                key.name, show_value(key, a), show_value(key, b));
    });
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
  fixed.compare_keys("material", material_keys, stored.material, requested.material);
  fixed.compare("time_step", stored.time_step, requested.time_step);
  // Where runs stop is part of their results (adaptive_stop: another rule is another
  // campaign); the snapshots a store holds are laid out by their interval when it is created.
  fixed.compare_keys("protocol", protocol_keys, stored.protocol, requested.protocol);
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
    // Every grid list may gain values (campaign_keys.hpp: OnResume::gain_values).
    for_each_key(grid_lists, [&](const auto& list) {
      lists.emplace_back(key + "." + std::string(list.name),
                         compare_list(a.*list.member, b.*list.member));
    });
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
