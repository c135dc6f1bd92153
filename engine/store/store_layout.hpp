#pragma once
// Names, types and codes of the store's schema (docs/store.md is its description; keep both in
// step). Everything that is a function of the run parameters lives under /results, everything
// about how and where it was computed under /provenance.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace orowan::engine::store_layout {

inline constexpr std::string_view format_name = "orowan-store";
inline constexpr std::int64_t format_version = 2;

inline constexpr const char* campaign_yaml = "/campaign/yaml";
inline constexpr const char* runs = "/results/runs";
inline constexpr const char* series = "/results/series";
inline constexpr const char* relaxed = "/results/relaxed";
inline constexpr const char* final_state = "/results/final";
inline constexpr const char* provenance = "/provenance";
inline constexpr const char* provenance_runs = "/provenance/runs";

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

}  // namespace orowan::engine::store_layout
