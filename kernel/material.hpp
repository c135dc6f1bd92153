#pragma once
// Material of the monodisperse spheres and the contact stiffnesses it implies (SI units).
//
// The stiffnesses are those of LAMMPS `pair_style granular` with
//   hertz/material E e nu  damping tsuji  tangential mindlin NULL 1.0 mu_p
// for two identical spheres:
//   effective modulus  E* = E / (2 (1 - nu^2)),  effective radius R* = d/4,
//   effective shear modulus G* = E / (4 (2 - nu)(1 + nu)).
//   Normal:     F_n = (4/3) E* sqrt(R* xi) xi = k_n xi^{3/2},  k_n = E sqrt(d) / (3 (1 - nu^2)).
//   Tangential: k_t(xi) = 8 G* sqrt(R* xi)     = k_t sqrt(xi),  k_t = E sqrt(d) / ((1+nu)(2-nu)).
// (Johnson, Contact Mechanics, 1985, ch. 4 and 7; LAMMPS docs of pair_style granular.)

#include <cmath>
#include <numbers>

namespace orowan::kernel {

struct Material {
  double density = 1000.0;     // rho [kg/m^3]
  double diameter = 1e-3;      // d [m]
  double youngs_modulus = 1e6; // E [Pa]
  double poisson_ratio = 0.45; // nu [-]
};

// Mass of one sphere, m = pi rho d^3 / 6 [kg]. The scene is 2D but the particles are spheres:
// LAMMPS `set density` in `dimension 2` keeps this 3D mass too.
inline double particle_mass(const Material& material) {
  const double d = material.diameter;
  return std::numbers::pi * material.density * d * d * d / 6.0;
}

// Moment of inertia of a solid sphere about its centre, I = m d^2 / 10 [kg m^2]
// (LAMMPS fix nve/sphere: 0.4 m r^2).
inline double moment_of_inertia(const Material& material) {
  const double d = material.diameter;
  return particle_mass(material) * d * d / 10.0;
}

// Effective mass of a pair of identical spheres, m_eff = m/2 [kg]. Used for wall contacts too:
// the walls are particles of the same mass (no `fix freeze`, which would change m_eff in LAMMPS).
inline double effective_mass(const Material& material) { return particle_mass(material) / 2.0; }

// Hertz normal stiffness k_n [N/m^{3/2}]: F_n = k_n xi^{3/2}.
inline double hertz_stiffness(const Material& material) {
  const double nu = material.poisson_ratio;
  return material.youngs_modulus * std::sqrt(material.diameter) / (3.0 * (1.0 - nu * nu));
}

// Mindlin tangential stiffness prefactor k_t [N/m^{3/2}]: the spring is k_t sqrt(xi).
inline double mindlin_stiffness(const Material& material) {
  const double nu = material.poisson_ratio;
  return material.youngs_modulus * std::sqrt(material.diameter) / ((1.0 + nu) * (2.0 - nu));
}

}  // namespace orowan::kernel
