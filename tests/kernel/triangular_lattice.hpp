#pragma once
// A perfect triangular crystal between two particle-wall rows, for tests that need a state
// whose every contact is known: N_x columns, rows k = 0 .. N_y + 1 at y = k sqrt(3) b / 2 with
// x = i b + (k mod 2) b / 2; row 0 is the bottom wall, row N_y + 1 the top wall, the N_x N_y
// particles between are mobile. Periodic in x with L = N_x b; H = sqrt(3) (N_y + 1) b / 2.
// Every particle touches its six nearest neighbours at distance b (< d for b < d); the next
// shell is at sqrt(3) b > d for b > d / sqrt(3).

#include <cmath>

#include "kernel/box.hpp"
#include "kernel/particles.hpp"

namespace orowan::kernel::test {

struct Lattice {
  Particles particles;
  Box box;
};

inline Lattice triangular_lattice(int columns, int mobile_rows, double spacing, double depth) {
  Lattice lattice;
  const double row_spacing = std::sqrt(3.0) * spacing / 2.0;
  Particles& p = lattice.particles;
  for (int k = 0; k <= mobile_rows + 1; ++k) {
    if (k == 1) p.mobile_begin = p.size();
    if (k == mobile_rows + 1) p.mobile_end = p.size();
    for (int i = 0; i < columns; ++i)
      p.push_back(i * spacing + (k % 2) * spacing / 2.0, k * row_spacing);
  }
  lattice.box.length = columns * spacing;
  lattice.box.height = (mobile_rows + 1) * row_spacing;
  lattice.box.depth = depth;
  return lattice;
}

}  // namespace orowan::kernel::test
