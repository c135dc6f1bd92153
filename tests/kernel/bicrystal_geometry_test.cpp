// The bicrystal construction against the formulas of the scene's specification (README, "The
// scene and the contact law"; reference: those formulas,
// evaluated here independently of kernel/bicrystal.cpp):
//   b = (1 - alpha) d, L = N_x b, H = sqrt(3) (N_y + 1) b / 2, row k at y = k sqrt(3) b / 2;
//   rows k = 0 .. N_y/2 (bottom wall, lower mobile half): N_x particles at x = i b + (k mod 2) b/2;
//   rows k = N_y/2 + 1 .. N_y + 1 (upper mobile half, top wall): N_x + 1 particles at
//   x = i b' + k b / 2 wrapped into [0, L), b' = N_x b / (N_x + 1);
//   mobile count N = N_x N_y + N_y / 2.
// Tolerances: counts exact; lengths and positions to 1e-12 d (a few roundings of O(L)).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernel/bicrystal.hpp"
#include "kernel/simulation.hpp"

namespace orowan::kernel::test {
namespace {

struct ShapeCase {
  int cells_x, rows;
  std::size_t mobile;  // expected N (README, "The scene and the contact law")
};

const std::vector<ShapeCase> shapes = {
    {100, 40, 4020}, {200, 40, 8020}, {400, 40, 16020}, {100, 80, 8040}};

TEST(BicrystalGeometry, CountsLengthAndHeight) {
  const Material material;
  const double d = material.diameter;
  for (const ShapeCase& c : shapes) {
    for (const double alpha : {0.02, 0.05, 0.09}) {
      const BicrystalShape shape{c.cells_x, c.rows, alpha};
      const BicrystalGeometry geometry = bicrystal_geometry(shape, material);
      const Particles p = build_bicrystal(shape, material);
      SCOPED_TRACE(testing::Message() << c.cells_x << "x" << c.rows << " alpha " << alpha);
      EXPECT_EQ(static_cast<std::size_t>(c.cells_x * c.rows + c.rows / 2), c.mobile);
      EXPECT_EQ(p.mobile_count(), c.mobile);
      EXPECT_EQ(geometry.mobile_count, c.mobile);
      EXPECT_EQ(p.mobile_begin, static_cast<std::size_t>(c.cells_x));  // bottom wall row
      EXPECT_EQ(p.size() - p.mobile_end, static_cast<std::size_t>(c.cells_x + 1));  // top wall
      EXPECT_EQ(p.size(), c.mobile + 2 * c.cells_x + 1);
      const double b = (1.0 - alpha) * d;
      EXPECT_NEAR(geometry.box.length, c.cells_x * b, 1e-12 * d);
      EXPECT_NEAR(geometry.box.height, std::sqrt(3.0) * (c.rows + 1) * b / 2.0, 1e-12 * d);
      EXPECT_EQ(geometry.box.depth, d);
      EXPECT_NEAR(geometry.box.volume(),
                  c.cells_x * b * std::sqrt(3.0) * (c.rows + 1) * b / 2.0 * d,
                  1e-12 * geometry.box.volume());
    }
  }
}

// Every particle at its formula position, rows in order, x in [0, L).
TEST(BicrystalGeometry, PositionsFollowTheFormulas) {
  const Material material;
  const double d = material.diameter;
  for (const ShapeCase& c : shapes) {
    const double alpha = 0.05;
    const BicrystalShape shape{c.cells_x, c.rows, alpha};
    const Particles p = build_bicrystal(shape, material);
    const double b = (1.0 - alpha) * d;
    const double upper_spacing = c.cells_x * b / (c.cells_x + 1);
    const double length = c.cells_x * b;
    std::size_t index = 0;
    for (int k = 0; k <= c.rows + 1; ++k) {
      const bool lower = k <= c.rows / 2;
      const int count = lower ? c.cells_x : c.cells_x + 1;
      for (int i = 0; i < count; ++i, ++index) {
        ASSERT_LT(index, p.size());
        double x = lower ? i * b + (k % 2) * b / 2.0 : i * upper_spacing + k * b / 2.0;
        x = std::fmod(x, length);
        EXPECT_NEAR(p.x[index], x, 1e-12 * d) << "row " << k << " i " << i;
        EXPECT_NEAR(p.y[index], k * std::sqrt(3.0) * b / 2.0, 1e-12 * d);
        EXPECT_GE(p.x[index], 0.0);
        EXPECT_LT(p.x[index], length);
        EXPECT_EQ(p.vx[index], 0.0);
        EXPECT_EQ(p.vy[index], 0.0);
        EXPECT_EQ(p.is_mobile(index), k >= 1 && k <= c.rows);
      }
    }
    EXPECT_EQ(index, p.size());
  }
}

// Inside each half the nearest-neighbour overlap is alpha d (lower half, spacing b) or a bit
// more along the rows of the upper half (spacing b' < b); where the halves meet, a particle of
// row N_y/2 + 1 can sit almost straight above one of row N_y/2, at distance ~sqrt(3) b / 2,
// i.e. an overlap of up to d - sqrt(3) b / 2 = 0.177 d for alpha = 0.05 (3.5 alpha d). The
// kernel's largest-overlap observable sees exactly this at the start.
TEST(BicrystalGeometry, HalvesOverlapFarBeyondAlphaWhereTheyMeet) {
  Scene scene;  // (100, 40), alpha 0.05
  const double d = scene.material.diameter;
  const double alpha = scene.shape.alpha;
  const double b = (1.0 - alpha) * d;
  const Particles p = build_bicrystal(scene.shape, scene.material);
  const double length = scene.shape.cells_x * b;
  const double row_spacing = std::sqrt(3.0) * b / 2.0;
  const int interface_row = scene.shape.rows / 2;
  double interface_overlap = 0.0, bulk_overlap = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[i] - p.x[j];
      dx -= length * std::round(dx / length);
      const double overlap = d - std::hypot(dx, p.y[i] - p.y[j]);
      if (overlap <= 0.0) continue;
      const int row_i = static_cast<int>(std::lround(p.y[i] / row_spacing));
      const int row_j = static_cast<int>(std::lround(p.y[j] / row_spacing));
      const bool across =
          std::min(row_i, row_j) == interface_row && std::max(row_i, row_j) == interface_row + 1;
      (across ? interface_overlap : bulk_overlap) =
          std::max(across ? interface_overlap : bulk_overlap, overlap);
    }
  }
  // Bulk: the upper rows' spacing b' = N_x b / (N_x + 1) gives overlap d - b' (rows) at most.
  const double upper_spacing = scene.shape.cells_x * b / (scene.shape.cells_x + 1);
  EXPECT_NEAR(bulk_overlap, d - upper_spacing, 1e-12 * d);
  EXPECT_GT(interface_overlap, 3.0 * alpha * d);
  EXPECT_LE(interface_overlap, d - row_spacing + 1e-12 * d);
  EXPECT_NEAR(interface_overlap, d - row_spacing, 1e-3 * d);  // some pair nearly aligned

  Simulation simulation(scene);
  simulation.start_frozen();
  EXPECT_NEAR(simulation.last_observables().max_overlap, interface_overlap, 1e-12 * d);
}

}  // namespace
}  // namespace orowan::kernel::test
