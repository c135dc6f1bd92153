#pragma once
// Paths, attribute names and codes of the store; its datasets, types and units are in
// store_schema.hpp (docs/store.md is generated from it). Everything that is a function of the run
// parameters lives under /results, everything about how and where it was computed under
// /provenance.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "store/store_schema.hpp"

namespace orowan::store_layout {

inline constexpr std::string_view format_name = "orowan-store";
inline constexpr std::int64_t format_version = 2;

inline constexpr const char* campaign = "/campaign";
inline constexpr const char* campaign_yaml = "/campaign/yaml";
inline constexpr const char* runs = "/results/runs";
inline constexpr const char* series = "/results/series";
inline constexpr const char* relaxed = "/results/relaxed";
inline constexpr const char* final_state = "/results/final";
// Written by `orowan reduce` (docs/reduce.md), absent before.
inline constexpr const char* reduced = "/results/reduced";
// Present only in stores of campaigns with protocol.snapshot_interval.
inline constexpr const char* snapshots = "/results/snapshots";
inline constexpr const char* provenance = "/provenance";
inline constexpr const char* provenance_runs = "/provenance/runs";
// Attribute of /provenance: the git commit of the build that created the store.
inline constexpr const char* git_commit_attribute = "git_commit";
// Attribute of /provenance: the kernel path every run of the store ran on (kernel/kernel_path.hpp,
// "x86-64-v3" or "x86-64-v4"); absent in stores written before paths were recorded.
inline constexpr const char* kernel_path_attribute = "kernel_path";

// Attributes of /campaign: the validated material [SI units] and protocol, so that a reader
// needs no YAML parser. Stores written before they existed hold only /campaign/yaml.
namespace campaign_attribute {
inline constexpr const char* density = "density";                    // rho [kg/m^3]
inline constexpr const char* diameter = "diameter";                  // d [m]
inline constexpr const char* youngs_modulus = "youngs_modulus";      // E [Pa]
inline constexpr const char* poisson_ratio = "poisson_ratio";        // nu [-]
inline constexpr const char* time_step_max = "time_step_max";        // [s]
inline constexpr const char* time_step_policy = "time_step_policy";  // "fixed" or "stable"
inline constexpr const char* time_step_safety = "time_step_safety";  // [-]
inline constexpr const char* relaxation_steps = "relaxation_steps";
inline constexpr const char* shear_steps = "shear_steps";
inline constexpr const char* record_interval = "record_interval";
inline constexpr const char* checkpoint_interval = "checkpoint_interval";
// The dislocation core's link distance over b = (1 - alpha) d (float64): the kernel's
// core_link_distance_over_b (kernel/dislocation_core.hpp), for readers that find the core again.
inline constexpr const char* core_link_distance_over_b = "core_link_distance_over_b";
// Present only for an adaptive campaign.
inline constexpr const char* target_relative_error = "adaptive_target_relative_error";
inline constexpr const char* min_strain = "adaptive_min_strain";
inline constexpr const char* check_interval = "adaptive_check_interval";
inline constexpr const char* window_fraction = "adaptive_window_fraction";
// Present only for a campaign with snapshots.
inline constexpr const char* snapshot_interval = "snapshot_interval";
}  // namespace campaign_attribute

// Widths of the fixed-length string columns [bytes] (store_schema.hpp).
inline constexpr std::size_t id_width = store_schema::id_width;
inline constexpr std::size_t failure_reason_width = store_schema::failure_reason_width;
inline constexpr std::size_t stop_reason_width = store_schema::stop_reason_width;
inline constexpr std::size_t host_width = store_schema::host_width;
inline constexpr std::size_t utc_width = store_schema::utc_width;

// /results/runs/kind; the words are the dataset's flag_meanings (store_schema.hpp).
enum class RunKind : std::int8_t { relaxation = 0, shear = 1 };

// /results/runs/status; the words are the dataset's flag_meanings.
enum class RunStatus : std::int8_t { pending = 0, running = 1, done = 2, failed = 3 };

// The codes above and the words the file carries beside them (flag_meanings) agree.
namespace flag_check {
template <class Code>
constexpr bool word_of(std::string_view meanings, Code code, std::string_view word) {
  return store_schema::flag_meaning(meanings, static_cast<std::size_t>(code)) == word;
}
constexpr std::string_view kinds =
    store_schema::find(store_schema::run_parameters, "kind")->flag_meanings;
constexpr std::string_view statuses =
    store_schema::find(store_schema::run_state, "status")->flag_meanings;
static_assert(store_schema::flag_count(kinds) == 2 &&
              word_of(kinds, RunKind::relaxation, "relaxation") &&
              word_of(kinds, RunKind::shear, "shear"));
static_assert(store_schema::flag_count(statuses) == 4 &&
              word_of(statuses, RunStatus::pending, "pending") &&
              word_of(statuses, RunStatus::running, "running") &&
              word_of(statuses, RunStatus::done, "done") &&
              word_of(statuses, RunStatus::failed, "failed"));
}  // namespace flag_check

// /results/series/<name>: the recorded observables of every shear run (kernel/observables.hpp).
inline constexpr std::array observables = store_schema::names_of(store_schema::series);

// /results/relaxed/<name> and /results/final/<name>: per-particle state, float64 (contacts int64).
inline constexpr std::array<std::string_view, store_schema::real_particle_field_count>
    particle_fields = {"x", "y", "vx", "vy", "omega"};
inline constexpr std::string_view contacts_field = "contacts";
static_assert(store_schema::particle_fields[0].name == particle_fields[0] &&
              store_schema::particle_fields[4].name == particle_fields[4] &&
              store_schema::particle_fields[5].name == contacts_field);

}  // namespace orowan::store_layout
