#pragma once
// The layout of a Checkpoint (checkpoint.hpp), by format.
//
// Format 2 (integers "format" = {2}): every scalar is an entry of its own.
//   reals:    x, y, vx, vy, omega, fx, fy, torque            per particle
//             list_shift_x, list_virial_weight               per listed pair
//             list_x_at_build, list_y_at_build               per particle
//             history_x, history_y                           per listed pair (empty: mu_p = 0)
//             wall_start_x, wall_image_shift                 per top-wall particle (shear)
//             wall_velocity, wall_displacement [m/s, m], wall_mean_force [N], shear_rate [1/s],
//             friction, core_previous_wrapped_x, core_unwrapped_x [m]        one value each
//   integers: list_first, list_second, list_group_begin      the neighbour list
//             format, step, wall_protocol, frictional, neighbor_builds, mobile_begin,
//             mobile_end, core_has_previous                                  one value each
// Format 1 (no "format" entry): the same arrays, the scalars by position instead:
//   reals "scalars"      = {wall_velocity, wall_displacement, wall_mean_force, shear_rate,
//                           friction}
//   reals "core_tracker" = {core_has_previous (0 or 1), core_previous_wrapped_x,
//                           core_unwrapped_x}
//   integers "state"     = {step, wall_protocol, frictional, neighbor_builds, mobile_begin,
//                           mobile_end}
// Simulation::checkpoint writes format 2; Simulation::restore reads both.

#include <cstdint>

namespace orowan::kernel {

inline constexpr std::int64_t checkpoint_format = 2;

}  // namespace orowan::kernel
