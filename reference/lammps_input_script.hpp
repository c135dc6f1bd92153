#pragma once
// The LAMMPS input script of a job (Debian `lmp`, 29 Sep 2021): the same contact law, the same
// integrator and the same wall protocol as the kernel (see kernel/top_wall.hpp):
//
//   pair_style granular
//   pair_coeff * * hertz/material E e nu damping tsuji tangential mindlin NULL 1.0 mu_p
//     (mu_p = 0 for frictionless runs, as in the study: a zero Coulomb cap)
//   fix nve/sphere on the mobile atoms, fix enforce2d;
//   bottom wall: not integrated at all (no `fix freeze`, which would make LAMMPS use the other
//     particle's mass as m_eff for wall contacts);
//   top wall:    shear       fix move linear v_w 0 0
//                relaxation  fix aveforce 0.0 NULL NULL + fix setforce NULL 0.0 0.0 + fix nve
//                frozen      not integrated;
//   neighbour list: skin from the scene, checked every step; wall-wall pairs excluded (the
//     kernel never lists them, and they move nothing).
//
// Output files, read back by lammps_output.hpp:
//   observables.txt   every observable_interval steps: step, sigma_xx, sigma_yy, sigma_xy
//                     (minus `compute stress/atom` summed over the mobile group, divided by
//                     V = L H d, see kernel/observables.hpp) and the number of contacts of
//                     mobile atoms (`compute contact/atom` over all atoms, summed over the
//                     mobile group: the compute only visits pairs whose first atom is in its
//                     group, so a mobile-group compute would miss wall-mobile pairs);
//   snapshot.<s>.txt  dump of id x y vx vy omegaz fx fy tqz after step s, sorted by id.

#include <string>

#include "lammps_job.hpp"

namespace orowan::reference {

inline constexpr const char* lammps_data_file_name = "data.lammps";
inline constexpr const char* lammps_input_file_name = "in.lammps";
inline constexpr const char* lammps_log_file_name = "log.lammps";
inline constexpr const char* lammps_observables_file_name = "observables.txt";

std::string lammps_snapshot_file_name(long step);

std::string lammps_input_script(const LammpsJob& job);

}  // namespace orowan::reference
