#pragma once
// The layout of a Checkpoint (checkpoint.hpp), by format.
//
// Format 3 (integers "format" = {3}): every scalar is an entry of its own; the contact law is
// named (contact_law_kind.hpp).
//   reals:    x, y, vx, vy, omega, fx, fy, torque            per particle
//             list_shift_x, list_virial_weight               per listed pair
//             list_x_at_build, list_y_at_build               per particle
//             history_x, history_y                           per listed pair (empty: mu_p = 0)
//             wall_start_x, wall_image_shift                 per top-wall particle (shear)
//             wall_velocity, wall_displacement [m/s, m], wall_mean_force [N], shear_rate [1/s],
//             friction, core_previous_wrapped_x, core_unwrapped_x [m]        one value each
//   integers: list_first, list_second, list_group_begin      the neighbour list
//             format, step, wall_protocol, neighbor_builds, mobile_begin, mobile_end,
//             core_has_previous                                              one value each
//   texts:    contact_law ("hertz_tsuji" or "hertz_mindlin_tsuji")
// Format 2 (integers "format" = {2}): as format 3, with the law as the integer "frictional"
//   (1: hertz_mindlin_tsuji, 0: hertz_tsuji) instead of the text "contact_law".
// Format 1 (no "format" entry): the arrays of format 2, the scalars by position instead:
//   reals "scalars"      = {wall_velocity, wall_displacement, wall_mean_force, shear_rate,
//                           friction}
//   reals "core_tracker" = {core_has_previous (0 or 1), core_previous_wrapped_x,
//                           core_unwrapped_x}
//   integers "state"     = {step, wall_protocol, frictional, neighbor_builds, mobile_begin,
//                           mobile_end}
// Simulation::checkpoint writes format 3; Simulation::restore reads all three. Both iterate one
// table of the fields (Simulation::checkpoint_fields, checkpoint_fields.hpp).

#include <cstdint>

namespace orowan::kernel {

inline constexpr std::int64_t checkpoint_format = 3;

}  // namespace orowan::kernel
