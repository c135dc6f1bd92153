#pragma once
// A kernel particle state as a LAMMPS data file (atom_style sphere, 2D layer at z = 0).
//
// Atom id = particle index + 1; types: 1 mobile, 2 bottom wall, 3 top wall. Each atom carries
// its diameter d and density rho (LAMMPS gives it the sphere mass pi rho d^3/6 even in
// `dimension 2`, the kernel's mass). Box: [0, L) in x (periodic), the particles' y range
// widened by `y_margin` on both sides (fixed boundary), [-d/2, d/2] in z. Velocities: vx vy 0,
// spin 0 0 omega. All reals are written with 17 significant digits, so LAMMPS reads back the
// kernel's doubles bit for bit.

#include <filesystem>
#include <ostream>

#include "kernel/box.hpp"
#include "kernel/material.hpp"
#include "kernel/particles.hpp"

namespace orowan::reference {

enum LammpsAtomType { mobile_type = 1, bottom_wall_type = 2, top_wall_type = 3 };

LammpsAtomType lammps_atom_type(const kernel::Particles& particles, std::size_t index);

void write_lammps_data(std::ostream& out, const kernel::Particles& particles,
                       const kernel::Box& box, const kernel::Material& material, double y_margin);

// Writes the data file at `path`; throws std::runtime_error naming the path if it cannot.
void write_lammps_data(const std::filesystem::path& path, const kernel::Particles& particles,
                       const kernel::Box& box, const kernel::Material& material, double y_margin);

}  // namespace orowan::reference
