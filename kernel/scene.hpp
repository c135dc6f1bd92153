#pragma once
// Everything that defines one simulation of the bicrystal, and its validation.

#include <string>

#include "bicrystal.hpp"
#include "material.hpp"
#include "tangential_damping.hpp"

namespace orowan::kernel {

struct Scene {
  Material material;
  BicrystalShape shape;
  double restitution = 0.4;   // nominal e typed into LAMMPS' tsuji damping, 0 < e <= 1
  double time_step = 8.9e-6;  // dt [s]
  // Neighbour skin in units of d. The list is rebuilt when a particle has moved skin/2, so a
  // larger skin means fewer rebuilds, and it costs nothing while the cutoff d + skin stays
  // below the second neighbours of the crystal at sqrt(3)(1 - alpha) d (1.645 d at alpha 0.05,
  // 1.576 d at 0.09): 0.5 d halves the rebuilds of 0.3 d in shear (docs/performance.md).
  double skin_fraction = 0.5;
  // How frictional contacts integrate their tangential damping (tangential_damping.hpp): the
  // LAMMPS scheme by default; exponential_stick_mode is stable to larger steps
  // (stability.hpp, max_stable_spin_time_step).
  TangentialDamping tangential_damping = TangentialDamping::explicit_half_step;
};

struct ShearSettings {
  double shear_rate = 1.0;  // [1/s]; top wall speed v_w = shear_rate H
  double friction = 0.0;    // mu_p >= 0
};

// Throws std::invalid_argument naming the parameter, its value and what is expected, e.g.
// "rows (N_y) = 41: must be even". `allow_unstable_time_step` skips only the time-step bound
// (for studies that deliberately go past it; the blow-up detector still watches the run).
void validate(const Scene& scene, bool allow_unstable_time_step = false);
void validate(const ShearSettings& settings);
void validate_step_count(const std::string& name, long steps);

}  // namespace orowan::kernel
