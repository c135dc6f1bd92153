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
#include "tangential_damping.hpp"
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

// The same bound with the damping integrated exponentially in the stick mode
// (TangentialDamping::exponential_stick_mode, tangential_damping.hpp).
//
// Each contact's tangential damping is eta_t = eta (1 - exp(-a)) / a with a = lambda dt, so the
// damping alone decays the mode's half-step speed by exactly exp(-a) per step instead of the
// explicit 1 - a. The mode's recursion is the explicit one with a replaced by
// a_eff = 1 - exp(-a):
//   z^2 - (2 - a_eff - b) z + (1 - a_eff) = 0,
// and Jury's conditions are |1 - a_eff| < 1 (0 < a_eff < 1: every a > 0), b > 0 and
// 2 a_eff + b < 4, i.e.
//   (w dt)^2 < 2 + 2 exp(-lambda dt):
// stable for every damping up to w dt = sqrt(2) (a -> inf) and up to 2 (the undamped bound
// 2/w) as a -> 0. a at the bound depends on e only (lambda / w ~ xi^{1/4} / xi^{1/4}): 3.86,
// 2.45, 1.49, 0.73 at e 0.2, 0.4, 0.6, 0.8. In units of dt_0 = 8.9e-6 s:
//   | alpha | explicit, e 0.2 / 0.4 / 0.6 / 0.8 | exponential, e 0.2 / 0.4 / 0.6 / 0.8 | 2/w  |
//   | 0.03  | 1.11 / 1.59 / 2.14 / 2.74         | 2.42 / 2.49 / 2.65 / 2.91            | 3.38 |
//   | 0.05  | 0.98 / 1.40 / 1.88 / 2.41         | 2.13 / 2.19 / 2.33 / 2.56            | 2.98 |
//   | 0.07  | 0.90 / 1.28 / 1.73 / 2.22         | 1.96 / 2.02 / 2.14 / 2.36            | 2.74 |
//   | 0.09  | 0.85 / 1.20 / 1.62 / 2.08         | 1.84 / 1.89 / 2.01 / 2.21            | 2.57 |
// (t_c/5 = 3.47, 3.05, 2.80, 2.63: the normal bound stays above it.)
// Accuracy in the mode: the product of the roots is exp(-a), the exact one, and their sum
// 1 + exp(-a) - b matches 2 exp(-a/2) cos(w_d dt) to second order in dt, so the stick mode is
// integrated to second order (the explicit scheme: first order, its product of roots is 1 - a).
// The price is off the mode: every contact's damping is scaled by the factor of the stiffest
// mode, so slower relative motion (translation, the slip of sliding or rolling contacts) is
// damped by eta (1 - exp(-a)) / a, not eta: 0.28 eta at a = 3.5 (0.9 of the bound at e 0.2),
// 0.73 eta at a = 0.66 (e 0.8). This first-order change of the slow dynamics is what the
// accuracy measurements judge (docs/performance.md, "Damping beyond the spin bound").
// Not chosen: (i) the trapezoidal rule in the mode per contact, F = -(k_t sqrt(xi) h + eta w) /
// (1 + a/2), reaches 2/w exactly (Jury: b < 4 for every a) but divides the spring too, so a
// stuck contact holding a static load carries (1 + a/2) times its history, ~3.7x at 2/w and e
// 0.2; (ii) scaling each sphere's spin kick by (1 - exp(-a)) / a (per particle) is stable for
// (w dt)^2 < 2 a coth(a/2) >= 4, beyond 2/w, but is a rotational inertia a / (1 - exp(-a))
// times the sphere's, ~3.6x at e 0.2.
inline double max_stable_spin_time_step_exponential(const Material& material, double alpha,
                                                    double restitution) {
  const StickSpinMode mode = stick_spin_mode(material, alpha, restitution);
  const double w = std::sqrt(mode.stiffness_rate);
  // f(dt) = (w dt)^2 - 2 - 2 exp(-lambda dt) rises with dt, < 0 at sqrt(2)/w, >= 0 at 2/w.
  double low = std::sqrt(2.0) / w, high = 2.0 / w;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (low + high);
    const double f =
        mode.stiffness_rate * mid * mid - 2.0 - 2.0 * std::exp(-mode.damping_rate * mid);
    (f < 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

// The spin bound of the scheme a run integrates its tangential damping with.
inline double max_stable_spin_time_step(const Material& material, double alpha, double restitution,
                                        TangentialDamping scheme) {
  return scheme == TangentialDamping::exponential_stick_mode
             ? max_stable_spin_time_step_exponential(material, alpha, restitution)
             : max_stable_spin_time_step(material, alpha, restitution);
}

}  // namespace orowan::kernel
