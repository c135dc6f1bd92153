// Spin stability of stick contacts (kernel/stability.hpp, max_stable_spin_time_step).
//
// Reference: the linear stability analysis of that header. In the relaxed crystal every contact
// sticks (mu_p is set so high that the Coulomb cap never acts); a uniform spin of 10 rad/s
// excites the gear-jamming mode d^2 theta/dt^2 = -(30/m)(k_t sqrt(xi) theta + eta theta'), which
// the half-step damping of fix nve/sphere integrates stably only below dt_spin. The bound is
// asserted to within 5%: at 0.95 dt_spin the spins must decay (RMS below 1% of the initial
// spin after 200 steps; measured 6e-4, what is left is the crystal's residual motion), at
// 1.05 dt_spin they must ring and grow (above 10x after 200 steps; measured 61x, and beyond
// 1.1 dt_spin the run blows up).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kernel/stability.hpp"
#include "small_relaxed_crystal.hpp"

namespace orowan::kernel {
namespace {

double rms_mobile_spin(const Particles& p) {
  double sum = 0.0;
  for (std::size_t i = p.mobile_begin; i < p.mobile_end; ++i) sum += p.omega[i] * p.omega[i];
  return std::sqrt(sum / static_cast<double>(p.mobile_count()));
}

// RMS spin after `steps` steps at `time_step` of the relaxed crystal given a uniform spin.
double spin_after(double time_step, long steps) {
  const Simulation relaxed = test::small_relaxed_crystal();
  Particles particles = relaxed.particles();
  constexpr double initial_spin = 10.0;  // [rad/s]: contact-point speeds 5 mm/s
  for (std::size_t i = particles.mobile_begin; i < particles.mobile_end; ++i)
    particles.omega[i] = initial_spin;
  Scene scene = relaxed.scene();
  scene.time_step = time_step;
  Simulation simulation(scene, particles, relaxed.box());
  simulation.start_frozen(/*friction=*/1e6);  // sticking everywhere
  simulation.advance(steps);
  if (simulation.failure()) return std::numeric_limits<double>::infinity();  // blew up
  return rms_mobile_spin(simulation.particles()) / initial_spin;
}

TEST(SpinStability, StickContactsDecayBelowTheBoundAndRingAboveIt) {
  const Scene scene = test::small_crystal_scene();
  const double bound =
      max_stable_spin_time_step(scene.material, scene.shape.alpha, scene.restitution);
  ASSERT_LT(1.05 * bound, max_stable_time_step(scene.material, scene.shape.alpha));
  EXPECT_LT(spin_after(0.95 * bound, 200), 0.01);
  EXPECT_GT(spin_after(1.05 * bound, 200), 10.0);
}

TEST(SpinStability, BoundSolvesTheJuryCriterion) {
  // 2a + b = 4 at dt_spin, with a = lambda dt and b = (w dt)^2.
  const Material material;
  for (const double alpha : {0.03, 0.09}) {
    for (const double restitution : {0.2, 0.8}) {
      const double dt = max_stable_spin_time_step(material, alpha, restitution);
      const StickSpinMode mode = stick_spin_mode(material, alpha, restitution);
      EXPECT_NEAR(2.0 * mode.damping_rate * dt + mode.stiffness_rate * dt * dt, 4.0, 1e-12);
    }
  }
  // Stronger damping (lower e) lowers the bound; the study's dt exceeds it at e 0.2, alpha 0.09.
  EXPECT_LT(max_stable_spin_time_step(material, 0.09, 0.2), 8.9e-6);
  EXPECT_GT(max_stable_spin_time_step(material, 0.05, 0.4), 8.9e-6);
}

}  // namespace
}  // namespace orowan::kernel
