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

#include "contact_constants.hpp"
#include "material.hpp"
#include "tsuji_damping.hpp"

namespace orowan::kernel {

inline double lattice_contact_time(const Material& material, double alpha) {
  const double tangent_stiffness =
      1.5 * hertz_stiffness(material) * std::sqrt(alpha * material.diameter);
  return std::numbers::pi * std::sqrt(effective_mass(material) / tangent_stiffness);
}

inline double max_stable_time_step(const Material& material, double alpha) {
  return lattice_contact_time(material, alpha) / 5.0;
}

// Spin stability of stick contacts (frictional runs only).
//
// A sticking Mindlin contact couples the spins of its spheres through the tangential spring
// k_t sqrt(xi) and the tangential damping eta_t, which LAMMPS `tangential mindlin NULL 1.0` sets
// equal to the normal Tsuji coefficient eta = kappa(e) sqrt(m_eff k_n) xi^{1/4}. The contact
// point slides at (d/2)(omega_i + omega_j) when the spheres do not translate, so the mode in
// which every sphere of the lattice spins alike (gears that jam) is the stiffest: with six
// contacts of lever arm d/2 and I = m d^2 / 10,
//   d^2 theta/dt^2 = -(30/m) (k_t sqrt(xi) theta + eta d theta/dt).
// fix nve/sphere evaluates eta with the half-step spin, so the damping term is integrated
// explicitly. For x'' = -w^2 x - lambda x' this scheme has the characteristic polynomial
// z^2 - (2 - a - b) z + (1 - a) with a = lambda dt, b = (w dt)^2, and is stable for
// 2a + b < 4 (Jury criterion; a < 2 follows). Solved for dt:
//   dt_spin = (-60 eta/m + sqrt((60 eta/m)^2 + 480 k_t sqrt(xi)/m)) / (60 k_t sqrt(xi)/m).
// Beyond it, stick contacts are unstable: the Coulomb cap bounds the growth, so a run does not
// blow up, but the spins ring at the time step and friction acts as if the contacts slipped:
// mu_b is biased, by an amount and even in a direction that depend on the cell (mu_p, alpha
// and the shear rate: measured in docs/time-step-audit.md). The damping grows as e falls and
// with alpha, so the bound is lowest at e 0.2, alpha 0.09: 7.5e-6 s < the study's 8.9e-6 s. At e
// 0.4, alpha 0.05 it is 1.25e-5 s = 1.4 dt_0, where the accuracy report sees friction lost.
// Evaluated at the pre-load overlap alpha d, like the bound above.
struct StickSpinMode {
  double damping_rate = 0.0;    // lambda = 30 eta / m [1/s]
  double stiffness_rate = 0.0;  // w^2 = 30 k_t sqrt(xi) / m [1/s^2]
};

inline StickSpinMode stick_spin_mode(const Material& material, double alpha, double restitution) {
  const double overlap = alpha * material.diameter;
  const double mass = particle_mass(material);
  const ContactConstants constants =
      make_contact_constants(material, restitution, /*friction=*/0.0, /*time_step=*/0.0);
  const double damping = tsuji_damping(constants, std::sqrt(overlap));  // eta [kg/s]
  return {30.0 * damping / mass, 30.0 * mindlin_stiffness(material) * std::sqrt(overlap) / mass};
}

// The root of 2 lambda dt + w^2 dt^2 = 4.
inline double max_stable_spin_time_step(const Material& material, double alpha,
                                        double restitution) {
  const StickSpinMode mode = stick_spin_mode(material, alpha, restitution);
  const double linear = 2.0 * mode.damping_rate;
  return (-linear + std::sqrt(linear * linear + 16.0 * mode.stiffness_rate)) /
         (2.0 * mode.stiffness_rate);
}

}  // namespace orowan::kernel
