#pragma once
// What a recording step measures (mobile particles only; their contacts with the walls count).
//
// Stress (Irving-Kirkwood / virial form, per unit volume of the layer V = L H d):
//   sigma_ab = -(1/V) sum_i S_ab^(i),  S_ab^(i) = -m v_a v_b - 1/2 sum_j r_ij,a F_ij,b
// with raw velocities (no streaming velocity removed) and r_ij = r_i - r_j, F_ij the force on i
// from j; this is minus LAMMPS' `compute stress/atom` summed over the mobile group, divided by
// V, so compressive stress is positive (sigma_yy > 0 in the confined crystal).
// Coordination Z = mean number of touching neighbours of a mobile particle; the deficit
// N (6 - Z) counts the contacts missing from the perfect triangular crystal.
// Rotational kinetic energy is recorded beside the total: a large rotational share flags the
// spin instability of stick contacts (stability.hpp).

namespace orowan::kernel {

struct Observables {
  long step = 0;                      // steps since the start of the phase
  double time = 0.0;                  // step dt [s]
  double strain = 0.0;                // shear_rate t (0 outside the shear phase)
  double sigma_xx = 0.0;              // [Pa]
  double sigma_yy = 0.0;              // [Pa]
  double sigma_xy = 0.0;              // [Pa], from r_x F_y
  double sigma_yx = 0.0;              // [Pa], from r_y F_x (differs from sigma_xy with friction)
  double coordination = 0.0;          // Z
  double coordination_deficit = 0.0;  // N (6 - Z)
  double kinetic_energy = 0.0;        // translational + rotational, mobile particles [J]
  double rotational_kinetic_energy = 0.0;  // (1/2) I omega^2 summed, mobile particles [J]
  double elastic_energy = 0.0;             // (2/5) k_n xi^{5/2} over all touching pairs [J]
  double wall_force_x = 0.0;               // total contact force on the top wall [N]
  double wall_force_y = 0.0;               // [N]
  double wall_displacement = 0.0;  // x displacement of the top wall since the phase began [m]
  double max_overlap = 0.0;        // largest xi [m]
  // The dislocation core (dislocation_core.hpp): clusters of mobile particles with Z != 6.
  double dislocation_count = 0.0;  // clusters of at least the minimum dislocation size
  double core_size = 0.0;          // particles in the largest cluster (0: a perfect crystal)
  double core_x = 0.0;  // its centre, unwrapped: continuous in time across the period [m]
  double core_y = 0.0;  // [m]
};

}  // namespace orowan::kernel
