#pragma once
// One stored particle state with what a viewer needs around it: the periodic cell, the wall
// rows and where in the run it was taken. Written by particle_formats.hpp.

#include <cstddef>
#include <limits>
#include <string>

#include "engine/store/particle_state.hpp"

namespace orowan::app {

struct ParticleFrame {
  engine::ParticleState state;        // kernel index order: bottom wall, mobile rows, top wall
  std::size_t bottom_wall_count = 0;  // the first particles (N_x)
  std::size_t top_wall_count = 0;     // the last particles (N_x + 1)
  double length = 0.0;                // periodic length L [m]
  double height = 0.0;                // H [m], between the wall rows
  double diameter = 0.0;              // d [m]
  long step = 0;                      // steps of the run when the state was stored
  double time_step = 0.0;             // [s]
  std::string run_id;
  std::string state_name;  // "relaxed", "final" or "snapshot_<k>"
  // Snapshots only: the shear strain at which it was taken (NaN: not written to the file).
  double strain = std::numeric_limits<double>::quiet_NaN();
};

// LAMMPS atom types of the exported scene (reference/lammps_data_file.hpp uses the same).
enum class ParticleType : int { mobile = 1, bottom_wall = 2, top_wall = 3 };

ParticleType particle_type(const ParticleFrame& frame, std::size_t index);

}  // namespace orowan::app
