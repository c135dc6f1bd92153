#include "lammps_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace orowan::reference {
namespace {

std::ifstream open_or_throw(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot read LAMMPS output {}", path.string()));
  return in;
}

[[noreturn]] void malformed(const std::filesystem::path& path, long line, const std::string& what) {
  throw std::runtime_error(
      fmt::format("LAMMPS output {}, line {}: expected {}", path.string(), line, what));
}

// Reads the line after the header `item`, e.g. "ITEM: TIMESTEP".
std::string line_after(std::istream& in, const std::filesystem::path& path, long& line_number,
                       const std::string& item) {
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind(item, 0) == 0) {
      if (!std::getline(in, line)) break;
      ++line_number;
      return line;
    }
  }
  malformed(path, line_number, "'" + item + "' followed by a value");
}

}  // namespace

LammpsSnapshot read_lammps_snapshot(const std::filesystem::path& path) {
  std::ifstream in = open_or_throw(path);
  long line_number = 0;
  LammpsSnapshot snapshot;
  snapshot.step = std::stol(line_after(in, path, line_number, "ITEM: TIMESTEP"));
  const std::size_t count = std::stoul(line_after(in, path, line_number, "ITEM: NUMBER OF ATOMS"));
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind("ITEM: ATOMS", 0) == 0) break;
  }
  const std::string expected_columns = "ITEM: ATOMS id x y vx vy omegaz fx fy tqz";
  if (line != expected_columns) malformed(path, line_number, "'" + expected_columns + "'");

  kernel::Particles& p = snapshot.particles;
  for (auto* field : {&p.x, &p.y, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque}) {
    field->assign(count, std::nan(""));
  }
  for (std::size_t n = 0; n < count; ++n) {
    if (!std::getline(in, line)) malformed(path, line_number + 1, fmt::format("{} atoms", count));
    ++line_number;
    std::istringstream fields(line);
    std::size_t id = 0;
    fields >> id;
    if (id < 1 || id > count) malformed(path, line_number, "an atom id in [1, atom count]");
    const std::size_t i = id - 1;
    fields >> p.x[i] >> p.y[i] >> p.vx[i] >> p.vy[i] >> p.omega[i] >> p.fx[i] >> p.fy[i] >>
        p.torque[i];
    if (!fields) malformed(path, line_number, "id x y vx vy omegaz fx fy tqz");
  }
  return snapshot;
}

std::vector<LammpsObservables> read_lammps_observables(const std::filesystem::path& path) {
  std::ifstream in = open_or_throw(path);
  std::vector<LammpsObservables> records;
  std::string line;
  long line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    LammpsObservables o;
    double contacts = 0.0;
    fields >> o.step >> o.sigma_xx >> o.sigma_yy >> o.sigma_xy >> contacts >> o.wall_force_x >>
        o.translational_energy >> o.rotational_energy;
    if (!fields) {
      malformed(path, line_number,
                "step sigma_xx sigma_yy sigma_xy contacts wall_force_x translational_energy "
                "rotational_energy");
    }
    o.mobile_contacts = std::lround(contacts);
    if (static_cast<double>(o.mobile_contacts) != contacts) {
      malformed(path, line_number, "an integral contact count");
    }
    records.push_back(o);
  }
  return records;
}

}  // namespace orowan::reference
