// Reading and validating a campaign file (format: docs/campaigns.md).
//
// Physical ranges are the kernel's (kernel::validate in kernel/scene.cpp holds each range
// once): every value is checked by validating a default scene in which only that value is
// replaced, and the kernel's "what is expected" is reported at the value's line and column.
// The keys of each section, their order and their checks: engine/campaign/campaign_keys.hpp.

#include "engine/campaign/campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "engine/campaign/campaign_keys.hpp"
#include "engine/campaign/yaml_fields.hpp"
#include "kernel/scene.hpp"
#include "kernel/stability.hpp"

namespace orowan::engine {
namespace {

// Campaign names end up in file names, HDF5 attributes and job names.
std::optional<std::string> check_name(const std::string& name) {
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
  if (plain) return std::nullopt;
  return "must consist of letters, digits, '_', '-' and '.'";
}

// What a key of `table` is, for the errors of a missing key: nested sections list their keys.
template <class Key>
std::string described(const Key& key) {
  if constexpr (Key::nested) {
    using Nested = typename Key::Value;
    return fmt::format("a map: {} ({})", key_names(keys_of(std::type_identity<Nested>{})),
                       key.description);
  } else {
    return std::string(key.description);
  }
}

template <class Table>
std::vector<ExpectedKey> expected_keys(const Table& table) {
  std::vector<ExpectedKey> expected;
  for_each_key(table, [&](const auto& key) {
    expected.push_back({key.name, described(key), std::decay_t<decltype(key)>::optional});
  });
  return expected;
}

// "a map: relaxation_steps, ... and, optionally, adaptive_stop and snapshot_interval".
template <class Table>
std::string map_of(const Table& table) {
  std::string required, optional;
  for_each_key(table, [&](const auto& key) {
    if (std::decay_t<decltype(key)>::optional) {
      optional += (optional.empty() ? "" : " and ") + std::string(key.name);
    } else {
      required += (required.empty() ? "" : ", ") + std::string(key.name);
    }
  });
  return "a map: " + required + (optional.empty() ? "" : " and, optionally, " + optional);
}

std::vector<ExpectedKey> top_keys() {
  return {
      {"name", "the campaign's name (letters, digits, '_', '-', '.')"},
      {"store", "the path of the HDF5 store, relative to the working directory"},
      {"material", map_of(material_keys)},
      {"time_step", "the time step dt [s], or a map: max, policy (fixed or stable), safety"},
      {"protocol", map_of(protocol_keys)},
      {"grid", map_of(grid_lists) + " (or a list of such maps)"},
  };
}
const std::vector<ExpectedKey> time_step_keys = {
    {"max", "the largest time step of any run [s]"},
    {"policy", "fixed (every run at max) or stable (each run below its stability bounds)"},
    {"safety", "stable: the fraction of each stability bound a run may take, in (0, 1]", true},
};

template <class T>
T read_value(const YamlFields& fields, const YAML::Node& node, const std::string& key,
             KeyCheck<T> check, const Protocol& protocol) {
  const auto checked = [&](const T& value) -> std::optional<std::string> {
    return check ? check(value, protocol) : std::nullopt;
  };
  if constexpr (std::is_same_v<T, long>) {
    return fields.whole_number(node, key, checked);
  } else {
    return fields.number(node, key, checked);
  }
}

// Reads the map `node` at `path` into `section`, key by key in the table's order (each check
// sees the protocol keys read before it: `protocol` may be `section` itself).
template <class Section, class Table>
void read_keys(const YamlFields& fields, const YAML::Node& node, const std::string& path,
               const Table& table, Section& section, const Protocol& protocol) {
  fields.require_keys(node, path, expected_keys(table));
  for_each_key(table, [&](const auto& key) {
    using Key = std::decay_t<decltype(key)>;
    using Value = typename Key::Value;
    const YAML::Node value_node = node[std::string(key.name)];
    if constexpr (Key::optional) {
      if (!value_node) return;
    }
    const std::string key_path = YamlFields::member(path, key.name);
    if constexpr (Key::nested) {
      Value nested;
      read_keys(fields, value_node, key_path, keys_of(std::type_identity<Value>{}), nested,
                protocol);
      section.*key.member = nested;
    } else {
      section.*key.member = read_value<Value>(fields, value_node, key_path, key.check, protocol);
    }
  });
}

kernel::Material read_material(const YamlFields& fields, const YAML::Node& node) {
  kernel::Material material;
  read_keys(fields, node, "material", material_keys, material, Protocol{});
  return material;
}

Protocol read_protocol(const YamlFields& fields, const YAML::Node& node) {
  Protocol protocol;
  read_keys(fields, node, "protocol", protocol_keys, protocol, protocol);
  return protocol;
}

std::vector<std::array<int, 2>> read_sizes(const YamlFields& fields, const YAML::Node& node,
                                           const std::string& sizes_key) {
  fields.require_list(node, sizes_key, "[N_x, N_y] pairs");
  std::vector<std::array<int, 2>> sizes;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = YamlFields::element(sizes_key, i);
    const YAML::Node& pair = node[i];
    if (!pair.IsSequence() || pair.size() != 2) {
      fields.fail(pair, key, "expected [N_x, N_y]: columns and (even) mobile rows");
    }
    const int cells_x = static_cast<int>(fields.whole_number(pair[0], key + ".N_x", [](long v) {
      return kernel_scene_expectation([v](kernel::Scene& s) {
        s.shape.cells_x = static_cast<int>(std::clamp<long>(v, -1, 1L << 30));
      });
    }));
    const int rows = static_cast<int>(fields.whole_number(pair[1], key + ".N_y", [](long v) {
      return kernel_scene_expectation([v](kernel::Scene& s) {
        s.shape.rows = static_cast<int>(std::clamp<long>(v, -1, 1L << 30));
      });
    }));
    const std::array<int, 2> size = {cells_x, rows};
    for (std::size_t j = 0; j < sizes.size(); ++j) {
      if (sizes[j] == size) {
        fields.fail(pair, key,
                    fmt::format("repeats {}; each value may appear once",
                                YamlFields::element(sizes_key, j)));
      }
    }
    sizes.push_back(size);
  }
  return sizes;
}

Grid read_grid(const YamlFields& fields, const YAML::Node& node, const std::string& key) {
  std::vector<ExpectedKey> expected;
  for_each_key(grid_lists, [&](const auto& list) {
    expected.push_back({list.name, std::string(list.description)});
  });
  fields.require_keys(node, key, expected);
  Grid grid;
  for_each_key(grid_lists, [&](const auto& list) {
    const YAML::Node list_node = node[std::string(list.name)];
    const std::string list_key = YamlFields::member(key, list.name);
    if constexpr (std::is_same_v<std::decay_t<decltype(list)>, GridList<std::array<int, 2>>>) {
      grid.*list.member = read_sizes(fields, list_node, list_key);
    } else {
      grid.*list.member = fields.number_list(
          list_node, list_key, [&](const double& value) { return list.check(value, Protocol{}); });
    }
  });
  return grid;
}

// `grid:` one map, or a list of maps (grid[0], grid[1], ...) whose products are joined.
std::vector<Grid> read_grids(const YamlFields& fields, const YAML::Node& node) {
  if (!node.IsSequence()) return {read_grid(fields, node, "grid")};
  fields.require_list(node, "grid", "grid maps (" + key_names(grid_lists) + ")");
  std::vector<Grid> grids;
  for (std::size_t i = 0; i < node.size(); ++i) {
    grids.push_back(read_grid(fields, node[i], YamlFields::element("grid", i)));
  }
  return grids;
}

TimeStep read_time_step(const YamlFields& fields, const YAML::Node& node) {
  const RangeCheck<double> positive_time_step = [](const double& value) {
    return key_check::time_step(value, Protocol{});
  };
  TimeStep time_step;
  if (!node.IsMap()) {
    time_step.max = fields.number(node, "time_step", positive_time_step);
    return time_step;
  }
  fields.require_keys(node, "time_step", time_step_keys);
  time_step.max = fields.number(node["max"], "time_step.max", positive_time_step);
  const std::string policy =
      fields.text(node["policy"], "time_step.policy",
                  [](const std::string& value) -> std::optional<std::string> {
                    if (value == "fixed" || value == "stable") return std::nullopt;
                    return "must be fixed or stable";
                  });
  time_step.policy = policy == "stable" ? TimeStepPolicy::stable : TimeStepPolicy::fixed;
  if (node["safety"]) {
    time_step.safety = fields.number(node["safety"], "time_step.safety", [](const double& value) {
      return key_check::time_step_safety(value, Protocol{});
    });
  }
  return time_step;
}

std::vector<double> all_alpha(const Campaign& campaign) {
  std::vector<double> alpha;
  for (const Grid& grid : campaign.grids)
    alpha.insert(alpha.end(), grid.alpha.begin(), grid.alpha.end());
  return alpha;
}

// The bound falls with alpha (stiffer contacts), so the largest alpha of the grid decides.
void check_time_step_bound(const YamlFields& fields, const YAML::Node& node,
                           const Campaign& campaign) {
  // The stable policy keeps every run below this bound by construction.
  if (campaign.time_step.policy == TimeStepPolicy::stable) return;
  const std::vector<double> alpha = all_alpha(campaign);
  const double largest_alpha = *std::max_element(alpha.begin(), alpha.end());
  const double bound = kernel::max_stable_time_step(campaign.material, largest_alpha);
  if (campaign.time_step.max > bound) {
    fields.fail(node, "time_step",
                fmt::format("must be <= {:.4g} s, the stability bound at the grid's largest "
                            "alpha {} (Hertz contact time / 5, kernel/stability.hpp)",
                            bound, largest_alpha));
  }
}

// Safety net: every relaxation scene of the grid passes the kernel's whole validation.
void check_scenes(const YamlFields& fields, const YAML::Node& node, const Campaign& campaign,
                  bool allow_unstable_time_step) {
  for (const Grid& grid : campaign.grids) {
    for (const auto& size : grid.sizes) {
      for (const double alpha : grid.alpha) {
        for (const double restitution : grid.restitution) {
          kernel::Scene scene;
          scene.material = campaign.material;
          scene.shape = {size[0], size[1], alpha};
          scene.restitution = restitution;
          scene.time_step = campaign.time_step.max;
          const bool skip_bound =
              allow_unstable_time_step || campaign.time_step.policy == TimeStepPolicy::stable;
          if (const auto expected =
                  kernel_expectation([&] { kernel::validate(scene, skip_bound); })) {
            fields.fail(node, "grid",
                        fmt::format("the scene N_x = {}, N_y = {}, alpha = {}, e = {}: {}", size[0],
                                    size[1], alpha, restitution, *expected));
          }
        }
      }
    }
  }
}

}  // namespace

Campaign parse_campaign(const std::string& yaml_text, const std::string& source_path,
                        bool allow_unstable_time_step) {
  const YamlFields fields(source_path);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& error) {
    fields.fail(error.mark, "(document)", "YAML syntax error", error.msg);
  }
  fields.require_keys(root, "", top_keys());

  Campaign campaign;
  campaign.source_path = source_path;
  campaign.source_text = yaml_text;
  campaign.name = fields.text(root["name"], "name", check_name);
  campaign.store = fields.text(root["store"], "store");
  campaign.material = read_material(fields, root["material"]);
  campaign.time_step = read_time_step(fields, root["time_step"]);
  campaign.protocol = read_protocol(fields, root["protocol"]);
  campaign.grids = read_grids(fields, root["grid"]);
  if (!allow_unstable_time_step) check_time_step_bound(fields, root["time_step"], campaign);
  check_scenes(fields, root["grid"], campaign, allow_unstable_time_step);
  return campaign;
}

Campaign load_campaign(const std::string& path, bool allow_unstable_time_step) {
  std::ifstream file(path);
  if (!file) throw CampaignError(path, "cannot read the campaign file");
  std::ostringstream text;
  text << file.rdbuf();
  return parse_campaign(text.str(), path, allow_unstable_time_step);
}

}  // namespace orowan::engine
