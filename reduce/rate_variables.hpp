#pragma once
// The dimensionless variables the study organises the steady friction mu_b by.
//
// Inertial number (GDR MiDi, Eur. Phys. J. E 14, 341 (2004)): ratio of the time a particle
// takes to rearrange under the confining stress, d / sqrt(P/rho), to the shear time 1/shear_rate:
//   I = shear_rate d / sqrt(sigma_yy / rho).
// Dislocation speed over sound speed v_d/v_s: the Orowan relation v_d = L H shear_rate / b
// (one dislocation of Burgers vector b in a layer L x H carries the whole shear), and
// v_s = sqrt(E sqrt(alpha) / rho), the scale of the speed of sound of a Hertzian crystal
// compressed to overlap alpha d. Both come from the store's run table (engine/store/).
// Deficit scaled by the overlap, N (6 - Z) alpha^{3/2}: the study's measure of how many
// contacts beyond the dislocation core have opened; a crystal with one dislocation sits at
// N (6 - Z) alpha^{3/2} <= 0.5 (the single-dislocation regime).

#include <cmath>

namespace orowan::reduce {

// I = shear_rate d / sqrt(sigma_yy / rho); shear_rate [1/s], d [m], sigma_yy [Pa], rho [kg/m^3].
inline double inertial_number(double shear_rate, double diameter, double sigma_yy, double density) {
  return shear_rate * diameter / std::sqrt(sigma_yy / density);
}

// N (6 - Z) alpha^{3/2}.
inline double scaled_deficit(double coordination_deficit, double alpha) {
  return coordination_deficit * std::pow(alpha, 1.5);
}

inline bool single_dislocation(double scaled_coordination_deficit, double threshold) {
  return scaled_coordination_deficit <= threshold;
}

}  // namespace orowan::reduce
