#include "lammps_data_file.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace orowan::reference {

LammpsAtomType lammps_atom_type(const kernel::Particles& particles, std::size_t index) {
  if (particles.is_mobile(index)) return mobile_type;
  return index < particles.mobile_begin ? bottom_wall_type : top_wall_type;
}

void write_lammps_data(std::ostream& out, const kernel::Particles& p, const kernel::Box& box,
                       const kernel::Material& material, double y_margin) {
  const auto [y_min, y_max] = std::minmax_element(p.y.begin(), p.y.end());
  const double d = material.diameter;
  fmt::print(out,
             "LAMMPS data file written by orowan (types: 1 mobile, 2 bottom wall, 3 top wall)\n\n");
  fmt::print(out, "{} atoms\n3 atom types\n\n", p.size());
  fmt::print(out, "0 {:.17g} xlo xhi\n", box.length);
  fmt::print(out, "{:.17g} {:.17g} ylo yhi\n", *y_min - y_margin, *y_max + y_margin);
  fmt::print(out, "{:.17g} {:.17g} zlo zhi\n\n", -0.5 * d, 0.5 * d);
  fmt::print(out, "Atoms # sphere\n\n");
  for (std::size_t i = 0; i < p.size(); ++i) {
    fmt::print(out, "{} {} {:.17g} {:.17g} {:.17g} {:.17g} 0\n", i + 1,
               static_cast<int>(lammps_atom_type(p, i)), d, material.density, p.x[i], p.y[i]);
  }
  fmt::print(out, "\nVelocities\n\n");
  for (std::size_t i = 0; i < p.size(); ++i) {
    fmt::print(out, "{} {:.17g} {:.17g} 0 0 0 {:.17g}\n", i + 1, p.vx[i], p.vy[i], p.omega[i]);
  }
}

void write_lammps_data(const std::filesystem::path& path, const kernel::Particles& particles,
                       const kernel::Box& box, const kernel::Material& material, double y_margin) {
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(fmt::format("cannot write LAMMPS data file {}", path.string()));
  write_lammps_data(out, particles, box, material, y_margin);
  if (!out)
    throw std::runtime_error(fmt::format("error writing LAMMPS data file {}", path.string()));
}

}  // namespace orowan::reference
