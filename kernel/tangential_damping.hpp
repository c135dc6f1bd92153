#pragma once
// How the tangential (Mindlin) damping of a contact is integrated in time.
//
//   explicit_half_step: LAMMPS `fix nve/sphere` with `pair_style granular ... tangential
//     mindlin NULL 1.0`: the damping force -eta v_t takes the half-step slip speed, i.e. the
//     damping is integrated explicitly. Stable for stick contacts below dt_spin
//     (stability.hpp, max_stable_spin_time_step). The default: the study's scheme, checked
//     against LAMMPS.
//   exponential_stick_mode: the damping coefficient of every contact is scaled so that, in the
//     stiffest spin mode of stick contacts (stability.hpp, StickSpinMode), the damping impulse
//     of one step is the exact exponential decay of that mode:
//       eta_t = eta (1 - exp(-a)) / a,   a = lambda dt = 30 eta dt / m,
//     with the contact's own eta. The spring, the Coulomb cap and the normal damping are
//     unchanged. Stable below max_stable_spin_time_step_exponential (stability.hpp), 1.7 ... 2.2x
//     dt_spin at e 0.2. As dt -> 0 it is the explicit scheme (the factor is 1 - a/2 + O(a^2)).

#include <cmath>

#include "material.hpp"

namespace orowan::kernel {

enum class TangentialDamping { explicit_half_step, exponential_stick_mode };

// The decay rate of the stick spin mode per unit of contact damping, lambda / eta = 30 / m
// [1/kg]: six contacts of lever arm d/2 on a sphere of inertia m d^2 / 10, each contact's slip
// speed d omega (stability.hpp).
inline double stick_spin_rate_per_damping(const Material& material) {
  return 30.0 / particle_mass(material);
}

// (1 - exp(-a)) / a for a = lambda dt >= 0, 1 at a = 0 (a contact without damping). With exp,
// not expm1, so that the pair loop vectorises it: the cancellation costs ~1e-16 / a relative,
// and a contact's a is below 1e-2 only in the first 1e-8 of its overlap (eta ~ xi^{1/4}).
inline double exponential_damping_factor(double a) {
  return a > 0.0 ? (1.0 - std::exp(-a)) / a : 1.0;
}

}  // namespace orowan::kernel
