// Long-run drift: the tiny (4,2) bicrystal (9 mobile particles between walls of 4 and
// 5) relaxed, then sheared frictionless at rate 1 for 10^7 steps of 8.9e-6 s: strain 89, the
// top wall travels 0.22 m, 58 periods L = 3.8 mm.
//
// Reference: closed forms. The top wall is moved by its prescribed law x_i(t) = x_i(0) + v_w t,
// v_w = rate H, computed from the step count (top_wall.hpp), never accumulated, so after N
// steps its displacement is exactly v_w (N dt) and the strain rate (N dt) (to 4 ulps: one
// rounding each way), and each wall particle sits at x_i(0) + v_w N dt modulo L to the
// rounding of that sum (8 ulps of |x| + L). A position accumulated step by step (x += v dt)
// would carry the random walk of 10^7 roundings, ~sqrt(10^7) = 3000 ulps, and fail.
// Wrapping: x is wrapped into [0, L) at every neighbour-list rebuild (here every ~10^4 steps)
// and moves less than half the skin between rebuilds, so every x stays in
// [-skin/2, L + skin/2] at all times and in [0, L) right after a rebuild; an unwrapped
// coordinate would reach 58 L.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "kernel/simulation.hpp"

namespace orowan::kernel::test {
namespace {

constexpr long chunk = 1000000;
constexpr int chunks = 10;  // 10^7 steps
constexpr double shear_rate = 1.0;

TEST(LongRunDrift, WallAndStrainFollowTheirClosedFormsAfterTenMillionSteps) {
  Scene scene;
  scene.shape = BicrystalShape{4, 2, 0.05};
  Simulation simulation(scene);
  simulation.start_relaxation();
  simulation.advance(20000);
  simulation.start_shear({shear_rate, 0.0});
  const Particles& p = simulation.particles();
  const double length = simulation.box().length;
  const double wall_velocity = shear_rate * simulation.box().height;
  const double dt = scene.time_step;
  const double half_skin = 0.5 * scene.skin_fraction * scene.material.diameter;
  const std::vector<double> wall_start(p.x.begin() + static_cast<std::ptrdiff_t>(p.mobile_end),
                                       p.x.end());
  const double eps = std::numeric_limits<double>::epsilon();

  for (int c = 1; c <= chunks; ++c) {
    simulation.advance(chunk, chunk);
    ASSERT_FALSE(simulation.failure().has_value()) << simulation.failure()->reason;
    const Observables& o = simulation.last_observables();
    const long steps = c * chunk;
    ASSERT_EQ(o.step, steps);
    const double displacement = wall_velocity * (static_cast<double>(steps) * dt);
    EXPECT_DOUBLE_EQ(o.wall_displacement, displacement) << "after " << steps << " steps";
    EXPECT_DOUBLE_EQ(o.strain, shear_rate * (static_cast<double>(steps) * dt));
    for (std::size_t k = 0; k < wall_start.size(); ++k) {
      const double x = p.x[p.mobile_end + k];
      const double offset = std::remainder(x - (wall_start[k] + displacement), length);
      EXPECT_LE(std::fabs(offset), 8 * eps * (std::fabs(wall_start[k] + displacement) + length))
          << "top wall particle " << k << " after " << steps << " steps";
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_GE(p.x[i], -half_skin) << "particle " << i << " after " << steps << " steps";
      EXPECT_LE(p.x[i], length + half_skin) << "particle " << i;
    }
  }

  // Right after the next rebuild every x is in [0, L).
  const std::size_t builds = simulation.neighbor_builds();
  for (long s = 0; s < 100000 && simulation.neighbor_builds() == builds; ++s) simulation.advance(1);
  ASSERT_GT(simulation.neighbor_builds(), builds);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.x[i], 0.0) << "particle " << i;
    EXPECT_LT(p.x[i], length) << "particle " << i;
  }
}

}  // namespace
}  // namespace orowan::kernel::test
