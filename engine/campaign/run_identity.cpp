#include "engine/campaign/run_identity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "engine/campaign/campaign_keys.hpp"

namespace orowan::engine {
namespace {

// %.17g round-trips every double; -0 is printed as 0 so that it names the same run.
std::string exact(double value) {
  return fmt::format("{:.17g}", value == 0.0 ? 0.0 : value);
}

void add(std::string& text, std::string_view key, double value) {
  text += fmt::format("{} {}\n", key, exact(value));
}

void add(std::string& text, std::string_view key, long value) {
  text += fmt::format("{} {}\n", key, value);
}

// The keys of `table` whose identity is one of `identities`, in the table's order; optional
// keys only when set (so that adding one kept the ids and hashes from before it), nested
// sections by their own keys.
template <class Section, class Table>
void add_keys(std::string& text, const Table& table, const Section& section,
              std::initializer_list<Identity> identities) {
  for_each_key(table, [&](const auto& key) {
    using Key = std::decay_t<decltype(key)>;
    if (std::find(identities.begin(), identities.end(), key.identity) == identities.end()) return;
    const auto& value = section.*key.member;
    if constexpr (Key::optional) {
      if (!value) return;
      if constexpr (Key::nested) {
        add_keys(text, keys_of(std::type_identity<typename Key::Value>{}), *value, identities);
      } else {
        add(text, key.identity_name, *value);
      }
    } else {
      add(text, key.identity_name, value);
    }
  });
}

constexpr std::initializer_list<Identity> every_identity = {
    Identity::every_run, Identity::shear_runs, Identity::campaign_only};

// Everything a relaxed state depends on.
void add_relaxation(std::string& text, const kernel::Scene& scene, const Protocol& protocol) {
  add_keys(text, material_keys, scene.material, every_identity);
  add(text, "N_x", static_cast<long>(scene.shape.cells_x));
  add(text, "N_y", static_cast<long>(scene.shape.rows));
  add(text, "alpha", scene.shape.alpha);
  add(text, "restitution", scene.restitution);
  add(text, "time_step", scene.time_step);
  add(text, "skin_fraction", scene.skin_fraction);
  add_keys(text, protocol_keys, protocol, {Identity::every_run});
}

template <typename T>
std::string sorted_list(std::vector<T> values) {
  std::sort(values.begin(), values.end());
  std::string text;
  for (const T& value : values) {
    if constexpr (std::is_same_v<T, double>) {
      text += fmt::format(" {}", exact(value));
    } else {
      text += fmt::format(" {}x{}", value[0], value[1]);
    }
  }
  return text;
}

}  // namespace

std::uint64_t fnv1a_64(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

std::string hex_digest(std::uint64_t hash) {
  return fmt::format("{:016x}", hash);
}

std::string relaxation_identity_text(const kernel::Scene& scene, const Protocol& protocol) {
  std::string text = "orowan-run 1\nkind relaxation\n";
  add_relaxation(text, scene, protocol);
  return text;
}

std::string shear_identity_text(const kernel::Scene& scene, const kernel::ShearSettings& shear,
                                const Protocol& protocol) {
  std::string text = "orowan-run 1\nkind shear\n";
  add_relaxation(text, scene, protocol);
  add(text, "shear_rate", shear.shear_rate);
  add(text, "friction", shear.friction);
  add_keys(text, protocol_keys, protocol, {Identity::shear_runs});
  return text;
}

std::string relaxation_id(const kernel::Scene& scene, const Protocol& protocol) {
  return hex_digest(fnv1a_64(relaxation_identity_text(scene, protocol)));
}

std::string shear_id(const kernel::Scene& scene, const kernel::ShearSettings& shear,
                     const Protocol& protocol) {
  return hex_digest(fnv1a_64(shear_identity_text(scene, shear, protocol)));
}

std::string campaign_identity_text(const Campaign& campaign) {
  std::string text = "orowan-campaign 1\n";
  text += fmt::format("name {}\n", campaign.name);
  add_keys(text, material_keys, campaign.material, every_identity);
  // A fixed time step is written as it always was, so those campaigns keep their hashes.
  add(text, "time_step", campaign.time_step.max);
  if (campaign.time_step.policy == TimeStepPolicy::stable) {
    text += "time_step_policy stable\n";
    add(text, "time_step_safety", campaign.time_step.safety);
  }
  // Every protocol key, those that stay out of run ids too (campaign_keys.hpp).
  add_keys(text, protocol_keys, campaign.protocol, every_identity);
  for (std::size_t g = 0; g < campaign.grids.size(); ++g) {
    const Grid& grid = campaign.grids[g];
    if (g > 0) text += fmt::format("grid {}\n", g);  // one grid hashes as it always did
    for_each_key(grid_lists, [&](const auto& list) {
      text += std::string(list.name) + sorted_list(grid.*list.member) + "\n";
    });
  }
  return text;
}

std::string campaign_hash(const Campaign& campaign) {
  return hex_digest(fnv1a_64(campaign_identity_text(campaign)));
}

}  // namespace orowan::engine
