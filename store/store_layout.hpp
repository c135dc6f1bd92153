#pragma once
// Names, types and codes of the store's schema (docs/store.md is its description; keep both in
// step). Everything that is a function of the run parameters lives under /results, everything
// about how and where it was computed under /provenance.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace orowan::store_layout {

inline constexpr std::string_view format_name = "orowan-store";
inline constexpr std::int64_t format_version = 2;

inline constexpr const char* campaign = "/campaign";
inline constexpr const char* campaign_yaml = "/campaign/yaml";
inline constexpr const char* runs = "/results/runs";
inline constexpr const char* series = "/results/series";
inline constexpr const char* relaxed = "/results/relaxed";
inline constexpr const char* final_state = "/results/final";
inline constexpr const char* provenance = "/provenance";
inline constexpr const char* provenance_runs = "/provenance/runs";

// Attributes of /campaign: the validated material [SI units] and protocol, so that a reader
// needs no YAML parser. Stores written before they existed hold only /campaign/yaml.
namespace campaign_attribute {
inline constexpr const char* density = "density";                  // rho [kg/m^3]
inline constexpr const char* diameter = "diameter";                // d [m]
inline constexpr const char* youngs_modulus = "youngs_modulus";    // E [Pa]
inline constexpr const char* poisson_ratio = "poisson_ratio";      // nu [-]
inline constexpr const char* time_step_max = "time_step_max";      // [s]
inline constexpr const char* time_step_policy = "time_step_policy";  // "fixed" or "stable"
inline constexpr const char* time_step_safety = "time_step_safety";  // [-]
inline constexpr const char* relaxation_steps = "relaxation_steps";
inline constexpr const char* shear_steps = "shear_steps";
inline constexpr const char* record_interval = "record_interval";
inline constexpr const char* checkpoint_interval = "checkpoint_interval";
// Present only for an adaptive campaign.
inline constexpr const char* target_relative_error = "adaptive_target_relative_error";
inline constexpr const char* min_strain = "adaptive_min_strain";
inline constexpr const char* check_interval = "adaptive_check_interval";
inline constexpr const char* window_fraction = "adaptive_window_fraction";
}  // namespace campaign_attribute

// Widths of the fixed-length string columns [bytes]; longer texts are cut.
inline constexpr std::size_t id_width = 16;
inline constexpr std::size_t failure_reason_width = 128;
inline constexpr std::size_t stop_reason_width = 64;
inline constexpr std::size_t host_width = 64;
inline constexpr std::size_t utc_width = 32;

// /results/runs/status
enum class RunStatus : std::int8_t { pending = 0, running = 1, done = 2, failed = 3 };

// /results/series/<name>: the recorded observables of every shear run (kernel/observables.hpp).
inline constexpr std::array<std::string_view, 19> observables = {"step",
                                                                 "strain",
                                                                 "sigma_xx",
                                                                 "sigma_yy",
                                                                 "sigma_xy",
                                                                 "sigma_yx",
                                                                 "coordination",
                                                                 "coordination_deficit",
                                                                 "kinetic_energy",
                                                                 "elastic_energy",
                                                                 "wall_force_x",
                                                                 "wall_force_y",
                                                                 "wall_displacement",
                                                                 "max_overlap",
                                                                 "rotational_kinetic_energy",
                                                                 "dislocation_count",
                                                                 "core_size",
                                                                 "core_x",
                                                                 "core_y"};

// /results/relaxed/<name> and /results/final/<name>: per-particle state, float64 (contacts int64).
inline constexpr std::array<std::string_view, 5> particle_fields = {"x", "y", "vx", "vy", "omega"};
inline constexpr std::string_view contacts_field = "contacts";

}  // namespace orowan::store_layout
