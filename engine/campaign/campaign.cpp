// Reading and validating a campaign file (format: docs/campaigns.md).
//
// Physical ranges are the kernel's (kernel::validate in kernel/scene.cpp holds each range
// once): every value is checked by validating a default scene in which only that value is
// replaced, and the kernel's "what is expected" is reported at the value's line and column.

#include "engine/campaign/campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "engine/campaign/yaml_fields.hpp"
#include "kernel/scene.hpp"
#include "kernel/stability.hpp"

namespace orowan::engine {
namespace {

// The kernel's complaint about a value, without its "name = value: " prefix (the campaign error
// names the key and value itself), or nothing if the kernel accepts it.
std::optional<std::string> kernel_expectation(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& error) {
    const std::string_view message = error.what();
    const std::size_t colon = message.find(": ");
    return std::string(colon == std::string_view::npos ? message : message.substr(colon + 2));
  }
  return std::nullopt;
}

// Checks one field of a default scene through kernel::validate (time-step bound left out: it
// is checked once against the whole grid, see check_time_step_bound).
template <typename T>
RangeCheck<T> scene_check(std::function<void(kernel::Scene&, T)> set) {
  return [set](const T& value) {
    return kernel_expectation([&] {
      kernel::Scene scene;
      set(scene, value);
      kernel::validate(scene, /*allow_unstable_time_step=*/true);
    });
  };
}

RangeCheck<double> shear_check(std::function<void(kernel::ShearSettings&, double)> set) {
  return [set](const double& value) {
    return kernel_expectation([&] {
      kernel::ShearSettings settings;
      set(settings, value);
      kernel::validate(settings);
    });
  };
}

RangeCheck<long> at_least(long minimum) {
  return [minimum](const long& value) -> std::optional<std::string> {
    if (value >= minimum) return std::nullopt;
    return fmt::format("must be >= {}", minimum);
  };
}

// Campaign names end up in file names, HDF5 attributes and job names.
std::optional<std::string> check_name(const std::string& name) {
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
  if (plain) return std::nullopt;
  return "must consist of letters, digits, '_', '-' and '.'";
}

const std::vector<ExpectedKey> top_keys = {
    {"name", "the campaign's name (letters, digits, '_', '-', '.')"},
    {"store", "the path of the HDF5 store, relative to the working directory"},
    {"material", "a map: density, diameter, youngs_modulus, poisson_ratio"},
    {"time_step", "the time step dt [s], or a map: max, policy (fixed or stable), safety"},
    {"protocol",
     "a map: relaxation_steps, shear_steps, record_interval, checkpoint_interval and, "
     "optionally, adaptive_stop and snapshot_interval"},
    {"grid", "a map: sizes, alpha, shear_rate, friction, restitution (or a list of such maps)"},
};
const std::vector<ExpectedKey> time_step_keys = {
    {"max", "the largest time step of any run [s]"},
    {"policy", "fixed (every run at max) or stable (each run below its stability bounds)"},
    {"safety", "stable: the fraction of each stability bound a run may take, in (0, 1]", true},
};
const std::vector<ExpectedKey> material_keys = {
    {"density", "rho [kg/m^3], > 0"},
    {"diameter", "d [m], > 0"},
    {"youngs_modulus", "E [Pa], > 0"},
    {"poisson_ratio", "nu, in (-1, 0.5)"},
};
const std::vector<ExpectedKey> protocol_keys = {
    {"relaxation_steps", "steps of every relaxation (mu_p = 0), >= 1"},
    {"shear_steps", "steps of every shear run, >= 1"},
    {"record_interval", "steps between two recorded observables, in [1, shear_steps]"},
    {"checkpoint_interval", "steps between two checkpoints of a running run, >= 1"},
    {"adaptive_stop",
     "a map: target_relative_error, min_strain, check_interval, window_fraction (optional: "
     "without it every shear run takes shear_steps)",
     /*optional=*/true},
    {"snapshot_interval",
     "steps between two stored configurations of a shear run, a multiple of record_interval "
     "(optional: without it no snapshots are kept)",
     /*optional=*/true},
};
const std::vector<ExpectedKey> adaptive_stop_keys = {
    {"target_relative_error",
     "the relative standard error of mu_b at which a run stops, in (0, 1)"},
    {"min_strain", "the shear strain before which a run never stops, >= 0"},
    {"check_interval", "steps between two stopping checks, a multiple of record_interval"},
    {"window_fraction",
     "the final fraction of the series averaged (the reducer's --window), in (0, 1]"},
};
const std::vector<ExpectedKey> grid_keys = {
    {"sizes", "a list of [N_x, N_y]"},
    {"alpha", "a list of overlaps in units of d"},
    {"shear_rate", "a list of shear rates [1/s]"},
    {"friction", "a list of friction coefficients mu_p"},
    {"restitution", "a list of nominal restitution coefficients e"},
};

kernel::Material read_material(const YamlFields& fields, const YAML::Node& node) {
  fields.require_keys(node, "material", material_keys);
  kernel::Material material;
  material.density =
      fields.number(node["density"], "material.density",
                    scene_check<double>([](auto& s, double v) { s.material.density = v; }));
  material.diameter =
      fields.number(node["diameter"], "material.diameter",
                    scene_check<double>([](auto& s, double v) { s.material.diameter = v; }));
  material.youngs_modulus =
      fields.number(node["youngs_modulus"], "material.youngs_modulus",
                    scene_check<double>([](auto& s, double v) { s.material.youngs_modulus = v; }));
  material.poisson_ratio =
      fields.number(node["poisson_ratio"], "material.poisson_ratio",
                    scene_check<double>([](auto& s, double v) { s.material.poisson_ratio = v; }));
  return material;
}

// A number in the open interval (low, high), or (low, high] if `high_included`.
RangeCheck<double> within(double low, double high, bool high_included) {
  return [=](const double& value) -> std::optional<std::string> {
    if (value > low && (value < high || (high_included && value == high))) return std::nullopt;
    return fmt::format("must be in ({}, {}{}", low, high, high_included ? "]" : ")");
  };
}

AdaptiveStop read_adaptive_stop(const YamlFields& fields, const YAML::Node& node,
                                const Protocol& protocol) {
  const std::string key = "protocol.adaptive_stop";
  fields.require_keys(node, key, adaptive_stop_keys);
  AdaptiveStop stop;
  stop.target_relative_error =
      fields.number(node["target_relative_error"], key + ".target_relative_error",
                    within(0.0, 1.0, /*high_included=*/false));
  stop.min_strain = fields.number(node["min_strain"], key + ".min_strain",
                                  [](const double& value) -> std::optional<std::string> {
                                    if (value >= 0.0) return std::nullopt;
                                    return "must be >= 0";
                                  });
  const long record_interval = protocol.record_interval;
  stop.check_interval = fields.whole_number(
      node["check_interval"], key + ".check_interval",
      [record_interval](const long& value) -> std::optional<std::string> {
        if (value >= 1 && value % record_interval == 0) return std::nullopt;
        return fmt::format(
            "must be a positive multiple of protocol.record_interval = {} (checks read the "
            "recorded series)",
            record_interval);
      });
  stop.window_fraction = fields.number(node["window_fraction"], key + ".window_fraction",
                                       within(0.0, 1.0, /*high_included=*/true));
  return stop;
}

Protocol read_protocol(const YamlFields& fields, const YAML::Node& node) {
  fields.require_keys(node, "protocol", protocol_keys);
  Protocol protocol;
  protocol.relaxation_steps =
      fields.whole_number(node["relaxation_steps"], "protocol.relaxation_steps", at_least(1));
  protocol.shear_steps =
      fields.whole_number(node["shear_steps"], "protocol.shear_steps", at_least(1));
  const long shear_steps = protocol.shear_steps;
  protocol.record_interval = fields.whole_number(
      node["record_interval"], "protocol.record_interval",
      [shear_steps](const long& value) -> std::optional<std::string> {
        if (value >= 1 && value <= shear_steps) return std::nullopt;
        return fmt::format(
            "must be in [1, protocol.shear_steps = {}] (every shear run records at least once)",
            shear_steps);
      });
  protocol.checkpoint_interval =
      fields.whole_number(node["checkpoint_interval"], "protocol.checkpoint_interval", at_least(1));
  if (node["adaptive_stop"]) {
    protocol.adaptive_stop = read_adaptive_stop(fields, node["adaptive_stop"], protocol);
  }
  if (node["snapshot_interval"]) {
    const long record_interval = protocol.record_interval;
    protocol.snapshot_interval = fields.whole_number(
        node["snapshot_interval"], "protocol.snapshot_interval",
        [record_interval, shear_steps](const long& value) -> std::optional<std::string> {
          if (value >= 1 && value % record_interval == 0 && value <= shear_steps)
            return std::nullopt;
          return fmt::format(
              "must be a positive multiple of protocol.record_interval = {}, at most "
              "protocol.shear_steps = {} (a snapshot falls on a recorded step)",
              record_interval, shear_steps);
        });
  }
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
    const int cells_x = static_cast<int>(
        fields.whole_number(pair[0], key + ".N_x", scene_check<long>([](auto& s, long v) {
                              s.shape.cells_x = static_cast<int>(std::clamp<long>(v, -1, 1L << 30));
                            })));
    const int rows = static_cast<int>(
        fields.whole_number(pair[1], key + ".N_y", scene_check<long>([](auto& s, long v) {
                              s.shape.rows = static_cast<int>(std::clamp<long>(v, -1, 1L << 30));
                            })));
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
  fields.require_keys(node, key, grid_keys);
  Grid grid;
  grid.sizes = read_sizes(fields, node["sizes"], key + ".sizes");
  grid.alpha =
      fields.number_list(node["alpha"], key + ".alpha",
                         scene_check<double>([](auto& s, double v) { s.shape.alpha = v; }));
  grid.shear_rate =
      fields.number_list(node["shear_rate"], key + ".shear_rate",
                         shear_check([](kernel::ShearSettings& s, double v) { s.shear_rate = v; }));
  grid.friction =
      fields.number_list(node["friction"], key + ".friction",
                         shear_check([](kernel::ShearSettings& s, double v) { s.friction = v; }));
  grid.restitution =
      fields.number_list(node["restitution"], key + ".restitution",
                         scene_check<double>([](auto& s, double v) { s.restitution = v; }));
  return grid;
}

// `grid:` one map, or a list of maps (grid[0], grid[1], ...) whose products are joined.
std::vector<Grid> read_grids(const YamlFields& fields, const YAML::Node& node) {
  if (!node.IsSequence()) return {read_grid(fields, node, "grid")};
  fields.require_list(node, "grid", "grid maps (sizes, alpha, shear_rate, friction, restitution)");
  std::vector<Grid> grids;
  for (std::size_t i = 0; i < node.size(); ++i) {
    grids.push_back(read_grid(fields, node[i], YamlFields::element("grid", i)));
  }
  return grids;
}

TimeStep read_time_step(const YamlFields& fields, const YAML::Node& node) {
  const RangeCheck<double> positive_time_step =
      scene_check<double>([](auto& s, double v) { s.time_step = v; });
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
    time_step.safety =
        fields.number(node["safety"], "time_step.safety", within(0.0, 1.0, /*high_included=*/true));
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
  fields.require_keys(root, "", top_keys);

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
