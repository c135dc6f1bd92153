#pragma once
// The speed scales of a sheared bicrystal holding one edge dislocation.
//
// Each pass of the dislocation across the period L slips the upper half-crystal by b over
// the lower one. Carrying the imposed wall speed v_w = H shear_rate by glide alone takes
// v_w / b passes per second, each covering L, so the dislocation moves at
//   v_d = L H shear_rate / b,       one pass every  t_pass = L / v_d = b / (H shear_rate).
// The lattice's sound speed scale follows from the linearised Hertz stiffness at the
// confining overlap alpha d, k_lin ~ E d sqrt(alpha), over the mass ~ rho d^3 and the spacing
// ~ d:
//   v_s = sqrt(E sqrt(alpha) / rho).
// v_d / v_s is the study's control parameter (the dislocation approaches the sound barrier
// near 1).

#include <cmath>

#include "kernel/bicrystal.hpp"
#include "kernel/material.hpp"

namespace orowan::engine {

// v_d [m/s]
inline double dislocation_speed(const kernel::BicrystalGeometry& geometry, double shear_rate) {
  return geometry.box.length * geometry.box.height * shear_rate / geometry.lattice_spacing;
}

// v_s [m/s]
inline double sound_speed(const kernel::Material& material, double alpha) {
  return std::sqrt(material.youngs_modulus * std::sqrt(alpha) / material.density);
}

// t_pass [s]: time between two passes of the dislocation.
inline double dislocation_pass_time(const kernel::BicrystalGeometry& geometry, double shear_rate) {
  return geometry.lattice_spacing / (geometry.box.height * shear_rate);
}

}  // namespace orowan::engine
