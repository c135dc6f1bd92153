#include "app/particle_formats.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>

namespace orowan::app {

ParticleType particle_type(const ParticleFrame& frame, std::size_t index) {
  if (index < frame.bottom_wall_count) return ParticleType::bottom_wall;
  if (index + frame.top_wall_count >= frame.state.size()) return ParticleType::top_wall;
  return ParticleType::mobile;
}

namespace {

// The y extent of the cell: every particle centre plus a radius either side [m].
std::pair<double, double> y_bounds(const ParticleFrame& frame) {
  const auto& y = frame.state.y;
  if (y.empty()) return {0.0, frame.height};
  const auto [low, high] = std::minmax_element(y.begin(), y.end());
  return {*low - 0.5 * frame.diameter, *high + 0.5 * frame.diameter};
}

}  // namespace

void write_extended_xyz(std::ostream& out, const ParticleFrame& frame) {
  const engine::ParticleState& s = frame.state;
  const auto [y_low, y_high] = y_bounds(frame);
  const double d = frame.diameter;
  fmt::print(out, "{}\n", s.size());
  // Cell vectors L x, (y_high - y_low) y, d z from Origin; periodic in x only. Types: 1 mobile,
  // 2 bottom wall, 3 top wall.
  fmt::print(out,
             "Lattice=\"{} 0 0 0 {} 0 0 0 {}\" Origin=\"0 {} {}\" "
             "pbc=\"T F F\" Properties=type:I:1:pos:R:3:velo:R:3:omega:R:1:radius:R:1:"
             "contacts:I:1 run=\"{}\" state={} step={} time_step={}{} units=SI\n",
             frame.length, y_high - y_low, d, y_low, -0.5 * d, frame.run_id, frame.state_name,
             frame.step, frame.time_step,
             std::isnan(frame.strain) ? std::string() : fmt::format(" strain={}", frame.strain));
  for (std::size_t i = 0; i < s.size(); ++i) {
    fmt::print(out, "{} {} {} 0 {} {} 0 {} {} {}\n", static_cast<int>(particle_type(frame, i)),
               s.x[i], s.y[i], s.vx[i], s.vy[i], s.omega[i], 0.5 * d, s.contacts[i]);
  }
}

void write_lammps_dump(std::ostream& out, const ParticleFrame& frame) {
  const engine::ParticleState& s = frame.state;
  const auto [y_low, y_high] = y_bounds(frame);
  const double d = frame.diameter;
  fmt::print(out, "ITEM: TIMESTEP\n{}\n", frame.step);
  fmt::print(out, "ITEM: NUMBER OF ATOMS\n{}\n", s.size());
  fmt::print(out, "ITEM: BOX BOUNDS pp ff pp\n");
  fmt::print(out, "0 {}\n{} {}\n{} {}\n", frame.length, y_low, y_high, -0.5 * d, 0.5 * d);
  fmt::print(out, "ITEM: ATOMS id type x y z vx vy vz omegaz radius contacts\n");
  for (std::size_t i = 0; i < s.size(); ++i) {
    fmt::print(out, "{} {} {} {} 0 {} {} 0 {} {} {}\n", i + 1,
               static_cast<int>(particle_type(frame, i)), s.x[i], s.y[i], s.vx[i], s.vy[i],
               s.omega[i], 0.5 * d, s.contacts[i]);
  }
}

}  // namespace orowan::app
