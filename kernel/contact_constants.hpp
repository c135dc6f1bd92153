#pragma once
// Constants of one contact law instance, derived once per run from the material, the nominal
// restitution e, the particle friction mu_p and the time step.

#include <cmath>

#include "material.hpp"
#include "tangential_damping.hpp"
#include "tsuji_damping.hpp"

namespace orowan::kernel {

struct ContactConstants {
  double diameter = 0.0;              // d [m]: spheres i, j touch when |r_i - r_j| < d
  double normal_stiffness = 0.0;      // k_n [N/m^{3/2}]
  double damping_prefactor = 0.0;     // kappa(e) sqrt(m_eff k_n): eta = prefactor xi^{1/4} [kg/s]
  double tangential_stiffness = 0.0;  // k_t [N/m^{3/2}]
  double friction = 0.0;              // mu_p, Coulomb cap |F_t| <= mu_p |F_n|
  double time_step = 0.0;             // dt [s], for the tangential displacement increment
  // The integration of the tangential damping (tangential_damping.hpp), and for
  // exponential_stick_mode a = lambda dt of a contact's stick spin mode per unit of its eta:
  // 30 dt / m [s/kg] (stability.hpp, StickSpinMode).
  TangentialDamping tangential_damping = TangentialDamping::explicit_half_step;
  double stick_mode_step_per_damping = 0.0;
};

inline ContactConstants make_contact_constants(const Material& material, double restitution,
                                               double friction, double time_step) {
  ContactConstants constants;
  constants.diameter = material.diameter;
  constants.normal_stiffness = hertz_stiffness(material);
  constants.damping_prefactor =
      tsuji_kappa(restitution) * std::sqrt(effective_mass(material) * constants.normal_stiffness);
  constants.tangential_stiffness = mindlin_stiffness(material);
  constants.friction = friction;
  constants.time_step = time_step;
  constants.stick_mode_step_per_damping = stick_spin_rate_per_damping(material) * time_step;
  return constants;
}

// The Tsuji damping coefficient at overlap xi, eta = kappa(e) sqrt(m_eff k_n) xi^{1/4} [kg/s]
// (sqrt_overlap = sqrt(xi)): the one definition, of the normal damping and of the tangential
// one, which LAMMPS `tangential mindlin NULL 1.0` sets equal to it.
inline double tsuji_damping(const ContactConstants& c, double sqrt_overlap) {
  return c.damping_prefactor * std::sqrt(sqrt_overlap);
}

}  // namespace orowan::kernel
