#pragma once
// A small bicrystal ((40, 8), alpha 0.05, e 0.4: 324 mobile particles) after 5000 relaxation
// steps, its dislocation formed, as the starting state of trajectory-comparison tests.

#include <algorithm>
#include <cmath>

#include "kernel/simulation.hpp"

namespace orowan::kernel::test {

inline Scene small_crystal_scene() {
  Scene scene;
  scene.shape = BicrystalShape{40, 8, 0.05};
  return scene;
}

inline Simulation small_relaxed_crystal() {
  Simulation simulation(small_crystal_scene());
  simulation.start_relaxation();
  simulation.advance(5000);
  return simulation;
}

// Largest |x_a - x_b| + |y_a - y_b| over all particles [m].
inline double max_position_difference(const Particles& a, const Particles& b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    largest = std::max(largest, std::fabs(a.x[i] - b.x[i]) + std::fabs(a.y[i] - b.y[i]));
  }
  return largest;
}

}  // namespace orowan::kernel::test
