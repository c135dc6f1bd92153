#include "bicrystal.hpp"

#include <cmath>

namespace orowan::kernel {

BicrystalGeometry bicrystal_geometry(const BicrystalShape& shape, const Material& material) {
  BicrystalGeometry geometry;
  const double b = (1.0 - shape.alpha) * material.diameter;
  geometry.lattice_spacing = b;
  geometry.upper_spacing = shape.cells_x * b / (shape.cells_x + 1);
  geometry.row_spacing = std::sqrt(3.0) * b / 2.0;
  geometry.box.length = shape.cells_x * b;
  geometry.box.height = std::sqrt(3.0) * (shape.rows + 1) * b / 2.0;
  geometry.box.depth = material.diameter;
  const std::size_t nx = static_cast<std::size_t>(shape.cells_x);
  const std::size_t ny = static_cast<std::size_t>(shape.rows);
  geometry.mobile_count = nx * ny + ny / 2;
  geometry.bottom_wall_count = nx;
  geometry.top_wall_count = nx + 1;
  return geometry;
}

Particles build_bicrystal(const BicrystalShape& shape, const Material& material) {
  const BicrystalGeometry geometry = bicrystal_geometry(shape, material);
  const double b = geometry.lattice_spacing;
  const double length = geometry.box.length;
  const int half = shape.rows / 2;
  Particles particles;
  const auto add_row = [&](int k) {
    const double y = k * geometry.row_spacing;
    if (k <= half) {
      for (int i = 0; i < shape.cells_x; ++i) particles.push_back(i * b + (k % 2) * b / 2.0, y);
    } else {
      for (int i = 0; i <= shape.cells_x; ++i) {
        const double x = i * geometry.upper_spacing + k * b / 2.0;
        particles.push_back(x - length * std::floor(x / length), y);
      }
    }
  };
  add_row(0);
  particles.mobile_begin = particles.size();
  for (int k = 1; k <= shape.rows; ++k) add_row(k);
  particles.mobile_end = particles.size();
  add_row(shape.rows + 1);
  return particles;
}

}  // namespace orowan::kernel
