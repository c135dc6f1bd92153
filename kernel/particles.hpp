#pragma once
// Particle data as a plain structure of arrays (one array per field, index = particle).
//
// Index order is row order and never changes during a run: the bottom wall row, then the mobile
// rows from bottom to top, then the top wall row. Neighbours are therefore close in memory, and
// index + 1 is the particle's LAMMPS atom id.

#include <cstddef>
#include <vector>

namespace orowan::kernel {

struct Particles {
  std::vector<double> x, y;    // position of the centre [m]; x wrapped into [0, L) at rebuilds
  std::vector<double> vx, vy;  // velocity [m/s]
  std::vector<double> omega;   // angular velocity about z [rad/s]
  std::vector<double> fx, fy;  // force [N]
  std::vector<double> torque;  // torque about z [N m]
  std::size_t mobile_begin = 0;  // [0, mobile_begin): bottom wall
  std::size_t mobile_end = 0;    // [mobile_begin, mobile_end): mobile; [mobile_end, size()): top wall

  std::size_t size() const { return x.size(); }
  std::size_t mobile_count() const { return mobile_end - mobile_begin; }
  bool is_mobile(std::size_t i) const { return i >= mobile_begin && i < mobile_end; }
  bool is_wall(std::size_t i) const { return !is_mobile(i); }

  // Adds one particle at rest.
  void push_back(double x_position, double y_position) {
    x.push_back(x_position);
    y.push_back(y_position);
    for (auto* field : {&vx, &vy, &omega, &fx, &fy, &torque}) field->push_back(0.0);
  }
};

}  // namespace orowan::kernel
