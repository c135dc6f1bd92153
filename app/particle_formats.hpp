#pragma once
// Text formats of one particle frame for viewers and analysis tools, in SI units:
//   extended XYZ (OVITO, ASE): Lattice = the cell (x periodic), one line per particle;
//   LAMMPS text dump (OVITO, LAMMPS read_dump): ITEM blocks, atom id = index + 1.
// The layer is 2-D: z = 0, vz = 0; the spin omega is about z.

#include <ostream>

#include "app/particle_frame.hpp"

namespace orowan::app {

void write_extended_xyz(std::ostream& out, const ParticleFrame& frame);
void write_lammps_dump(std::ostream& out, const ParticleFrame& frame);

}  // namespace orowan::app
