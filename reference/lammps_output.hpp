#pragma once
// Readers of the files a job's input script makes LAMMPS write (see lammps_input_script.hpp).
// Each throws std::runtime_error naming the file and line when the content is not as expected.

#include <filesystem>
#include <vector>

#include "kernel/particles.hpp"

namespace orowan::reference {

// Per-particle state after a step; particles are indexed by atom id - 1 (the kernel's index).
// Only x y vx vy omega fx fy torque are filled (mobile_begin/mobile_end are left at 0).
struct LammpsSnapshot {
  long step = 0;
  kernel::Particles particles;
};

// The mobile-group observables of one step (the same definitions as kernel/observables.hpp).
struct LammpsObservables {
  long step = 0;
  double sigma_xx = 0.0;              // [Pa]
  double sigma_yy = 0.0;              // [Pa]
  double sigma_xy = 0.0;              // [Pa], from r_x F_y (LAMMPS' xy virial component)
  long mobile_contacts = 0;           // contacts of mobile atoms: Z = mobile_contacts / N
  double wall_force_x = 0.0;          // contact force on the top wall [N]
  double translational_energy = 0.0;  // mobile atoms (LAMMPS compute ke) [J]
  double rotational_energy = 0.0;     // mobile atoms (compute erotate/sphere) [J]
};

LammpsSnapshot read_lammps_snapshot(const std::filesystem::path& path);

std::vector<LammpsObservables> read_lammps_observables(const std::filesystem::path& path);

}  // namespace orowan::reference
