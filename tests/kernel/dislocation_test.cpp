// Relaxation of the default bicrystal ((100, 40), alpha 0.05, e 0.4, mu_p 0, 1e5 steps of
// 8.9e-6 s) forms exactly one edge dislocation out of the one-column misfit between the halves.
//
// A perfect compressed triangular crystal has Z = 6 everywhere (stress_test.cpp). Around an
// edge dislocation the dilated side of the core is stretched beyond the pre-compression and
// contacts open there: the non-six-fold particles mark the core. Definitions used here:
//  - core particles: mobile particles with Z != 6 (Simulation::contact_numbers, walls counted);
//  - one cluster: core particles linked when closer than 1.5 b (nearest neighbours at ~b, the
//    next shell at sqrt(3) b) form a single connected component;
//  - compact: every core particle lies within 8 b of the cluster centroid (x taken periodic),
//    a small fraction of the period L = 100 b. Two separate dislocations, or a misfit smeared
//    along the 100 b long interface, fail one of the two.
//  - documented range of N(6 - Z): 5 .. 40 on every record after the first 1e4 steps. Estimate:
//    the Volterra edge-dislocation strain ~ b / (4 pi (1 - nu) r) with the triangular
//    crystal's nu = 1/3 exceeds the pre-strain alpha / (1 - alpha) = 0.053 within r ~ 2.3 b;
//    on the tensile half of that disc ~10 particles lose ~1.5 contacts each, N(6 - Z) ~ 15.
//    The range allows a factor ~3 either way around it: it rules out a perfect crystal (0) and
//    an opened interface (~N_x = 100); telling one core from two is the cluster checks' job.
// The run takes ~7 s in Release (4020 mobile particles x 1e5 steps).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kernel/simulation.hpp"

namespace orowan::kernel::test {
namespace {

TEST(Dislocation, RelaxationFormsOneCompactCore) {
  const Scene scene;  // (100, 40), alpha 0.05, e 0.4, dt 8.9e-6 s
  Simulation simulation(scene);
  simulation.start_relaxation();
  const long steps = 100000;
  const long formation_steps = 10000;
  long records_in_range = 0, records_checked = 0;
  double min_deficit = 1e300, max_deficit = -1e300;
  simulation.advance(steps, 1000, [&](const Observables& o) {
    if (o.step < formation_steps) return;
    ++records_checked;
    min_deficit = std::min(min_deficit, o.coordination_deficit);
    max_deficit = std::max(max_deficit, o.coordination_deficit);
    if (o.coordination_deficit >= 5.0 && o.coordination_deficit <= 40.0) ++records_in_range;
  });
  ASSERT_FALSE(simulation.failure().has_value()) << simulation.failure()->reason;
  EXPECT_EQ(records_checked, (steps - formation_steps) / 1000 + 1);
  EXPECT_EQ(records_in_range, records_checked)
      << "N(6-Z) ranged over [" << min_deficit << ", " << max_deficit << "]";

  const Particles& p = simulation.particles();
  const std::vector<int> contacts = simulation.contact_numbers();
  const double b = (1.0 - scene.shape.alpha) * scene.material.diameter;
  const double length = simulation.box().length;
  std::vector<std::size_t> core;
  double deficit = 0.0;
  for (std::size_t i = p.mobile_begin; i < p.mobile_end; ++i) {
    deficit += 6.0 - contacts[i];
    if (contacts[i] != 6) core.push_back(i);
  }
  // The per-particle contact numbers add up to the recorded deficit of the last step.
  EXPECT_EQ(deficit, simulation.last_observables().coordination_deficit);
  ASSERT_FALSE(core.empty());

  const auto periodic_dx = [&](std::size_t i, std::size_t j) {
    const double dx = p.x[i] - p.x[j];
    return dx - length * std::round(dx / length);
  };
  // Connected components by flood fill over the 1.5 b links.
  std::vector<int> component(core.size(), -1);
  int components = 0;
  for (std::size_t seed = 0; seed < core.size(); ++seed) {
    if (component[seed] >= 0) continue;
    std::vector<std::size_t> stack{seed};
    component[seed] = components;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t c = 0; c < core.size(); ++c) {
        if (component[c] >= 0) continue;
        const double dy = p.y[core[a]] - p.y[core[c]];
        if (std::hypot(periodic_dx(core[a], core[c]), dy) < 1.5 * b) {
          component[c] = components;
          stack.push_back(c);
        }
      }
    }
    ++components;
  }
  EXPECT_EQ(components, 1) << core.size() << " core particles";

  // Centroid with x relative to the first core particle (minimum image), then the radius.
  double mean_dx = 0.0, mean_y = 0.0;
  for (const std::size_t i : core) {
    mean_dx += periodic_dx(i, core.front());
    mean_y += p.y[i];
  }
  mean_dx /= static_cast<double>(core.size());
  mean_y /= static_cast<double>(core.size());
  double radius = 0.0;
  for (const std::size_t i : core) {
    radius = std::max(radius, std::hypot(periodic_dx(i, core.front()) - mean_dx, p.y[i] - mean_y));
  }
  EXPECT_LE(radius, 8.0 * b) << core.size() << " core particles";
}

}  // namespace
}  // namespace orowan::kernel::test
