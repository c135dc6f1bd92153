#pragma once
// Motion of the top wall row. The bottom wall row never moves.
//
//   frozen      — fixed (tests);
//   relaxation  — fixed in y, no rotation, rigid in x under the mean x force on its particles
//                 (LAMMPS: fix aveforce 0.0 NULL NULL + fix setforce NULL 0.0 0.0 + fix nve);
//   shear       — x_i(t) = x_i(0) + v_w t with v_w = shear_rate H, computed from the step count
//                 (LAMMPS: fix move linear v_w 0 0), so the wall position never drifts.

#include <cmath>
#include <cstddef>
#include <vector>

#include "particles.hpp"

namespace orowan::kernel {

enum class WallProtocol { frozen, relaxation, shear };

struct TopWall {
  WallProtocol protocol = WallProtocol::frozen;
  double velocity = 0.0;             // x velocity of the rigid wall [m/s]
  double displacement = 0.0;         // x displacement since the phase began [m]
  std::vector<double> start_x;       // shear: x_i at the start of the shear phase [m]
  std::vector<double> image_shift;   // shear: multiple of L subtracted to keep x_i in [0, L)

  double mean_force_x(const Particles& p) const {
    double sum = 0.0;
    for (std::size_t i = p.mobile_end; i < p.size(); ++i) sum += p.fx[i];
    return sum / static_cast<double>(p.size() - p.mobile_end);
  }

  // Prescribed x displacement of the sheared wall after `step` steps [m].
  double shear_displacement(long step, double time_step) const {
    return velocity * (static_cast<double>(step) * time_step);
  }

  void start_shear(const Particles& p, double wall_velocity) {
    protocol = WallProtocol::shear;
    velocity = wall_velocity;
    displacement = 0.0;
    start_x.assign(p.x.begin() + static_cast<std::ptrdiff_t>(p.mobile_end), p.x.end());
    image_shift.assign(start_x.size(), 0.0);
  }
};

}  // namespace orowan::kernel
