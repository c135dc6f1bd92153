#pragma once
// Time-step bound from the Hertz contact time.
//
// In the confined crystal every contact is pre-loaded to the overlap alpha d, where the Hertz
// law F = k_n xi^{3/2} has the tangent stiffness k_lin = (3/2) k_n sqrt(alpha d). A pair at this
// stiffness oscillates with half period (the contact time of the linearised contact)
//   t_c = pi sqrt(m_eff / k_lin).
// Velocity Verlet on the triangular lattice (six such springs, dynamical-matrix eigenvalue at
// most 6 k_lin/m) is linearly stable for dt < 2 sqrt(m / (6 k_lin)) = t_c / 2.72. Flow raises
// overlaps above alpha d and Hertz stiffens with overlap, so the accepted bound keeps a factor
// of ~1.8 below that: dt_max = t_c / 5. For d = 1e-3, E = 1e6, nu = 0.45, rho = 1000:
// dt_max = 2.34e-5 s at alpha 0.09 and 2.72e-5 s at alpha 0.05 (default dt 8.9e-6 s).

#include <cmath>
#include <numbers>

#include "material.hpp"

namespace orowan::kernel {

inline double lattice_contact_time(const Material& material, double alpha) {
  const double tangent_stiffness =
      1.5 * hertz_stiffness(material) * std::sqrt(alpha * material.diameter);
  return std::numbers::pi * std::sqrt(effective_mass(material) / tangent_stiffness);
}

inline double max_stable_time_step(const Material& material, double alpha) {
  return lattice_contact_time(material, alpha) / 5.0;
}

}  // namespace orowan::kernel
