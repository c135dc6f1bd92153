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
// The same for the exponential integration of the damping (TangentialDamping::
// exponential_stick_mode) at 0.95 and 1.05 of its bound max_stable_spin_time_step_exponential,
// which is 1.56x the explicit one at this e 0.4 (measured: 4e-4 at 0.95, 35x at 1.05, blow-up
// at 1.1; the same tolerances as above); and both closed forms against the spectral
// radius of the mode's 2x2 amplification matrix, computed from the schemes' update rules
// (below 1 at 0.999 of the bound, above 1 at 1.001).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "kernel/hertz_mindlin_tsuji.hpp"
#include "kernel/hertz_mindlin_tsuji_exponential_damping.hpp"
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
double spin_after(double time_step, long steps,
                  TangentialDamping scheme = TangentialDamping::explicit_half_step) {
  const Simulation relaxed = test::small_relaxed_crystal();
  Particles particles = relaxed.particles();
  constexpr double initial_spin = 10.0;  // [rad/s]: contact-point speeds 5 mm/s
  for (std::size_t i = particles.mobile_begin; i < particles.mobile_end; ++i)
    particles.omega[i] = initial_spin;
  Scene scene = relaxed.scene();
  scene.time_step = time_step;
  scene.tangential_damping = scheme;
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

TEST(SpinStability, ExponentialDampingDecaysBelowItsBoundAndRingsAboveIt) {
  const Scene scene = test::small_crystal_scene();
  constexpr TangentialDamping scheme = TangentialDamping::exponential_stick_mode;
  const double bound =
      max_stable_spin_time_step(scene.material, scene.shape.alpha, scene.restitution, scheme);
  EXPECT_GT(bound,
            1.5 * max_stable_spin_time_step(scene.material, scene.shape.alpha, scene.restitution));
  ASSERT_LT(1.05 * bound, max_stable_time_step(scene.material, scene.shape.alpha));
  EXPECT_LT(spin_after(0.95 * bound, 200, scheme), 0.01);
  EXPECT_GT(spin_after(1.05 * bound, 200, scheme), 10.0);
}

// Spectral radius of the stick mode's step (x_n, dt u_{n+1/2}) -> (x_{n+1}, dt u_{n+3/2}):
//   x_{n+1} = x_n + dt u_{n+1/2},  dt u_{n+3/2} = (1 - a_eff) dt u_{n+1/2} - b x_{n+1},
// the matrix [[1, 1], [-b, 1 - a_eff - b]], with a_eff the damping's share of one step.
double amplification_radius(double damping_share, double b) {
  const double m00 = 1.0, m01 = 1.0, m10 = -b, m11 = 1.0 - damping_share - b;
  const double half_trace = 0.5 * (m00 + m11);
  const std::complex<double> root =
      std::sqrt(std::complex<double>(half_trace * half_trace - (m00 * m11 - m01 * m10)));
  return std::max(std::abs(half_trace + root), std::abs(half_trace - root));
}

TEST(SpinStability, BoundsAreWhereTheAmplificationMatrixReachesRadiusOne) {
  const Material material;
  for (const double alpha : {0.03, 0.05, 0.09}) {
    for (const double restitution : {0.2, 0.4, 0.8}) {
      SCOPED_TRACE(testing::Message() << "alpha " << alpha << ", e " << restitution);
      const StickSpinMode mode = stick_spin_mode(material, alpha, restitution);
      const double explicit_bound = max_stable_spin_time_step(material, alpha, restitution);
      const double exponential_bound =
          max_stable_spin_time_step_exponential(material, alpha, restitution);
      EXPECT_GT(exponential_bound, explicit_bound);
      EXPECT_LT(exponential_bound, 2.0 / std::sqrt(mode.stiffness_rate));
      for (const double factor : {0.999, 1.001}) {
        const double expected_above = factor > 1.0;
        // Explicit: the damping takes a = lambda dt of the step.
        double dt = factor * explicit_bound;
        double a = mode.damping_rate * dt;
        EXPECT_EQ(amplification_radius(a, mode.stiffness_rate * dt * dt) > 1.0, expected_above);
        // Exponential: the kernel's factor, a_eff = a (1 - exp(-a)) / a.
        dt = factor * exponential_bound;
        a = mode.damping_rate * dt;
        EXPECT_EQ(amplification_radius(a * exponential_damping_factor(a),
                                       mode.stiffness_rate * dt * dt) > 1.0,
                  expected_above);
      }
    }
  }
}

TEST(SpinStability, ExponentialLawScalesOnlyTheTangentialDamping) {
  // A pre-loaded pair (xi = 0.05 d) whose contact point slips at 1 mm/s, no history, a cap that
  // never acts: the tangential force is pure damping, -eta_t w, the normal force that of the
  // LAMMPS law.
  const Material material;
  const double dt = 2e-5;
  ContactConstants constants = make_contact_constants(material, 0.2, 1e6, dt);
  PairInput pair;
  pair.dx = 0.95 * material.diameter;
  pair.spin_sum = -2.0;  // w = -(d/2)(omega_i + omega_j) = 1e-3 m/s
  const PairOutput lammps = HertzMindlinTsuji{constants}.evaluate(pair, false);
  constants.tangential_damping = TangentialDamping::exponential_stick_mode;
  const PairOutput exponential =
      HertzMindlinTsujiExponentialDamping{{constants}}.evaluate(pair, false);
  const double eta = constants.damping_prefactor * std::pow(0.05 * material.diameter, 0.25);
  const double a = 30.0 * eta * dt / particle_mass(material);
  EXPECT_GT(a, 1.0);
  EXPECT_EQ(exponential.fx, lammps.fx);
  EXPECT_NEAR(exponential.torque / lammps.torque, (1.0 - std::exp(-a)) / a, 1e-12);
  EXPECT_NE(lammps.torque, 0.0);
}

}  // namespace
}  // namespace orowan::kernel
