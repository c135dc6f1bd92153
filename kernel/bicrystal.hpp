#pragma once
// The mismatched bicrystal that relaxes into one edge dislocation.
//
// A triangular crystal of N_y mobile rows between two particle-wall rows, compressed so that
// nearest neighbours overlap by alpha d: lattice spacing b = (1 - alpha) d, row k at
// y = k sqrt(3) b / 2, period L = N_x b, height H = sqrt(3) (N_y + 1) b / 2.
//   - bottom wall row k = 0 and mobile rows k = 1 .. N_y/2: N_x particles at x = i b + (k mod 2) b/2;
//   - mobile rows k = N_y/2 + 1 .. N_y and top wall row k = N_y + 1: N_x + 1 particles at
//     x = i b' + k b / 2 (wrapped into [0, L)), b' = N_x b / (N_x + 1).
// The upper half holds one extra column: relaxation turns the mismatch into one edge
// dislocation. Mobile count N = N_x N_y + N_y / 2.

#include <cstddef>

#include "box.hpp"
#include "material.hpp"
#include "particles.hpp"

namespace orowan::kernel {

struct BicrystalShape {
  int cells_x = 100;    // N_x, columns of the lower half
  int rows = 40;        // N_y, mobile rows (even)
  double alpha = 0.05;  // overlap of nearest neighbours in units of d, 0 < alpha < 0.5
};

struct BicrystalGeometry {
  double lattice_spacing = 0.0;  // b = (1 - alpha) d [m]
  double upper_spacing = 0.0;    // b' = N_x b / (N_x + 1) [m]
  double row_spacing = 0.0;      // sqrt(3) b / 2 [m]
  Box box;                       // L = N_x b, H = sqrt(3)(N_y + 1) b / 2, depth d
  std::size_t mobile_count = 0;  // N = N_x N_y + N_y / 2
  std::size_t bottom_wall_count = 0;  // N_x
  std::size_t top_wall_count = 0;     // N_x + 1
};

BicrystalGeometry bicrystal_geometry(const BicrystalShape& shape, const Material& material);

// All particles at rest, in row order (see particles.hpp).
Particles build_bicrystal(const BicrystalShape& shape, const Material& material);

}  // namespace orowan::kernel
