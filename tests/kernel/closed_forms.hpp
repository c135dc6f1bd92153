#pragma once
// Closed forms the kernel tests compare against, written from the formulas of the scene's
// specification (README, "The scene and the contact law") and of
// Johnson, Contact Mechanics (1985), independently of kernel/material.hpp (which they check).
// Two identical spheres of diameter d, density rho, Young's modulus E, Poisson ratio nu.

#include <cmath>
#include <numbers>

#include "kernel/material.hpp"

namespace orowan::kernel::test {

// m = pi rho d^3 / 6 [kg]
inline double sphere_mass(const Material& m) {
  return std::numbers::pi * m.density * std::pow(m.diameter, 3) / 6.0;
}

// I = m d^2 / 10 [kg m^2] (solid sphere, 2/5 m R^2)
inline double sphere_inertia(const Material& m) {
  return sphere_mass(m) * m.diameter * m.diameter / 10.0;
}

// m_eff = m/2 for two identical spheres [kg]
inline double pair_mass(const Material& m) {
  return sphere_mass(m) / 2.0;
}

// k_n = E sqrt(d) / (3 (1 - nu^2)) [N/m^{3/2}]: F_n = k_n xi^{3/2}
// (= (4/3) E_eff sqrt(R_eff), E_eff = E / (2 (1 - nu^2)), R_eff = d/4).
inline double normal_stiffness(const Material& m) {
  return m.youngs_modulus * std::sqrt(m.diameter) /
         (3.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
}

// k_t = E sqrt(d) / ((1 + nu)(2 - nu)) [N/m^{3/2}]: tangential spring k_t sqrt(xi)
// (= 8 G_eff sqrt(R_eff), G_eff = E / (4 (2 - nu)(1 + nu))).
inline double tangential_stiffness(const Material& m) {
  return m.youngs_modulus * std::sqrt(m.diameter) /
         ((1.0 + m.poisson_ratio) * (2.0 - m.poisson_ratio));
}

// Duration of an elastic Hertz collision of two spheres at approach speed v [s]:
//   t_c = 2 (xi_max / v) int_0^1 dx / sqrt(1 - x^{5/2}),  int = sqrt(pi) Gamma(7/5) / Gamma(9/10),
//   xi_max = (5 m_eff v^2 / (4 k_n))^{2/5}.
// Numerically t_c = 2.8682 (m_eff^2 / (R_eff E_eff^2 v))^{1/5}, the textbook "2.868" form.
inline double hertz_contact_time(const Material& m, double approach_speed) {
  const double max_overlap = std::pow(
      5.0 * pair_mass(m) * approach_speed * approach_speed / (4.0 * normal_stiffness(m)), 0.4);
  const double integral = std::sqrt(std::numbers::pi) * std::tgamma(1.4) / std::tgamma(0.9);
  return 2.0 * max_overlap / approach_speed * integral;
}

}  // namespace orowan::kernel::test
