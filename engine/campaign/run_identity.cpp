#include "engine/campaign/run_identity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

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

void add_material(std::string& text, const kernel::Material& material) {
  add(text, "density", material.density);
  add(text, "diameter", material.diameter);
  add(text, "youngs_modulus", material.youngs_modulus);
  add(text, "poisson_ratio", material.poisson_ratio);
}

// Everything a relaxed state depends on.
void add_relaxation(std::string& text, const kernel::Scene& scene, const Protocol& protocol) {
  add_material(text, scene.material);
  add(text, "N_x", static_cast<long>(scene.shape.cells_x));
  add(text, "N_y", static_cast<long>(scene.shape.rows));
  add(text, "alpha", scene.shape.alpha);
  add(text, "restitution", scene.restitution);
  add(text, "time_step", scene.time_step);
  add(text, "skin_fraction", scene.skin_fraction);
  add(text, "relaxation_steps", protocol.relaxation_steps);
}

// The adaptive stopping settings decide where a shear run ends. They are added only when set,
// so that the ids of fixed-length runs are those they always had.
void add_adaptive_stop(std::string& text, const std::optional<AdaptiveStop>& stop) {
  if (!stop) return;
  add(text, "adaptive_target_relative_error", stop->target_relative_error);
  add(text, "adaptive_min_strain", stop->min_strain);
  add(text, "adaptive_check_interval", stop->check_interval);
  add(text, "adaptive_window_fraction", stop->window_fraction);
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
  add(text, "shear_steps", protocol.shear_steps);
  add(text, "record_interval", protocol.record_interval);
  add_adaptive_stop(text, protocol.adaptive_stop);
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
  add_material(text, campaign.material);
  // A fixed time step is written as it always was, so those campaigns keep their hashes.
  add(text, "time_step", campaign.time_step.max);
  if (campaign.time_step.policy == TimeStepPolicy::stable) {
    text += "time_step_policy stable\n";
    add(text, "time_step_safety", campaign.time_step.safety);
  }
  add(text, "relaxation_steps", campaign.protocol.relaxation_steps);
  add(text, "shear_steps", campaign.protocol.shear_steps);
  add(text, "record_interval", campaign.protocol.record_interval);
  add(text, "checkpoint_interval", campaign.protocol.checkpoint_interval);
  add_adaptive_stop(text, campaign.protocol.adaptive_stop);
  // Added only when set, so that campaigns without snapshots keep their hashes. Snapshots do
  // not change what a run computes, only what is kept of it, so they stay out of run ids.
  if (campaign.protocol.snapshot_interval) {
    add(text, "snapshot_interval", *campaign.protocol.snapshot_interval);
  }
  for (std::size_t g = 0; g < campaign.grids.size(); ++g) {
    const Grid& grid = campaign.grids[g];
    if (g > 0) text += fmt::format("grid {}\n", g);  // one grid hashes as it always did
    text += "sizes" + sorted_list(grid.sizes) + "\n";
    text += "alpha" + sorted_list(grid.alpha) + "\n";
    text += "shear_rate" + sorted_list(grid.shear_rate) + "\n";
    text += "friction" + sorted_list(grid.friction) + "\n";
    text += "restitution" + sorted_list(grid.restitution) + "\n";
  }
  return text;
}

std::string campaign_hash(const Campaign& campaign) {
  return hex_digest(fnv1a_64(campaign_identity_text(campaign)));
}

}  // namespace orowan::engine
