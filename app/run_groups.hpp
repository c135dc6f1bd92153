#pragma once
// `status`'s table for a large campaign: the runs counted by state in groups of equal
// parameters (by default one group per scene: crystal size, alpha and e, i.e. one relaxation
// and the shear runs that start from it).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "app/store_runs.hpp"

namespace orowan::app {

// What `status` calls a run's state; the columns of the group table, in this order.
enum class RunState : int { pending, running, done, converged, failed };
inline constexpr std::size_t state_count = 5;

// done and not stopped early -> done; stopped early by the adaptive rule -> converged.
RunState state_of(const engine::RunRecord& record);

// An axis of the group table: "size" (N_x and N_y), "alpha", "restitution", "shear_rate",
// "friction" or "kind". Relaxations have no shear rate and no friction: "-" in those columns.
inline constexpr std::array<const char*, 6> group_axes = {"size",       "alpha",    "restitution",
                                                          "shear_rate", "friction", "kind"};
inline constexpr const char* default_group_axes = "size,alpha,restitution";

// Parses "size,alpha,restitution" (aliases rate, mu_p, e accepted); throws std::invalid_argument
// naming the unknown axis.
std::vector<std::string> parse_group_axes(const std::string& text);

struct RunGroup {
  std::vector<std::string> labels;  // one per column of the key (size gives N_x and N_y)
  std::vector<double> key;          // the values the labels show (sort order)
  std::size_t runs = 0;
  std::array<std::size_t, state_count> counts{};  // by RunState
  double particle_steps = 0.0;                    // planned
  double finished_particle_steps = 0.0;  // of ended runs, and of running ones to their checkpoint
};

// The column titles of the key for `axes`: size -> "N_x", "N_y"; the others by their name in
// the campaign file, in the text table and in JSON alike.
std::vector<std::string> key_titles(const std::vector<std::string>& axes);

// The runs of `rows` in groups by `axes`, sorted by their key.
std::vector<RunGroup> group_runs(const StoreRuns& runs, const std::vector<std::size_t>& rows,
                                 const std::vector<std::string>& axes);

// The sum of `groups` (labels empty).
RunGroup total_of(const std::vector<RunGroup>& groups);

}  // namespace orowan::app
