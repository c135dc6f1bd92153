// Energy balance of the hard contact parameters: alpha 0.09 (stiffest contacts),
// e 0.2 (strongest damping, kappa 0.72) and mu_p 0.3 (frequent slip), each on a (50,20)
// bicrystal relaxed for 10^4 steps and sheared at rate 1 to a strain of 0.178 (2 10^4 steps),
// other parameters the study's (alpha 0.05, e 0.4, mu_p 0.1, dt 8.9e-6 s).
//
// Reference: conservation of energy, W_wall = dK + dU_n + dU_t + D_n + D_t
// (kernel/energy_balance.hpp). The terms are integrated so that velocity Verlet leaves only
// its own O(dt^2) energy error in the residual: the trapezoid error of the Hertz work and a
// bounded end term dt^2 |F|^2 / (8 m) + dt^2 T^2 / (8 I). Measured |residual| / W_wall here
// (dt = 8.9e-6 s, dt/2, dt/4; each halving divides it by ~4):
//   alpha 0.09, mu_p 0.1:  7.3e-7, 1.8e-7, 4.6e-8   (ratios 4.0, 4.0)
//   e 0.2,      mu_p 0.1:  1.3e-4, 1.2e-7, 3.1e-8   (ratios 1000, 4.0)
//   e 0.2,      mu_p 0:    7.5e-6, 1.9e-6, 4.7e-7   (ratios 3.9, 4.1)
//   mu_p 0.3:              5.2e-5, 1.3e-5, 3.0e-6   (ratios 3.8, 4.5)
// e 0.2 with friction is the exception: dt = 8.9e-6 s lies above the spin stability bound of
// stick contacts at e 0.2 (8.7e-6 s at alpha 0.05, kernel/stability.hpp), the spins ring at the
// time step (bounded by the Coulomb cap), and the residual is the Verlet end term of their
// torques; at dt/2, below the bound, it is 1000 times smaller. Tolerances: about 3x (4x for the
// ringing case) the measured value at dt, and the dt^2 scaling (ratio in [3, 5], or > 100 for
// the ringing case) from a second run at dt/2. A term left out or mis-signed would leave a
// residual of its own size: D_n >= 1% and dU_n >= 3% of W_wall here, far above these bounds,
// dK 1.5e-4 .. 1.5e-2 of W_wall, above them but in the ringing case. A work integral that is
// not the discrete one velocity Verlet conserves leaves an O(dt) residual: the rectangle rule
// with F_{n+1} alone (tried) fails every case here, its residual halving, not quartering.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../kernel/small_relaxed_crystal.hpp"
#include "balanced_shear.hpp"
#include "kernel/simulation.hpp"

namespace orowan::kernel::test {
namespace {

constexpr double strain = 0.178;
constexpr double shear_rate = 1.0;
constexpr long relaxation_steps = 10000;
const double default_time_step = Scene{}.time_step;

Scene hard_scene(double alpha, double restitution) {
  Scene scene;
  scene.shape = BicrystalShape{50, 20, alpha};
  scene.restitution = restitution;
  return scene;
}

// The checks every case shares: no blow-up, the dissipations have their sign, the balance
// closes to `tolerance` of W_wall.
void expect_balance_closes(const BalancedShear& run, bool frictional, double tolerance) {
  SCOPED_TRACE(describe(run));
  EXPECT_FALSE(run.failure.has_value());
  const EnergyBalance& b = run.balance;
  EXPECT_GT(b.wall_work, 0.0);
  EXPECT_GT(b.normal_damping, 0.0);
  if (frictional) {
    EXPECT_GT(b.tangential_dissipation, 0.0);
  } else {
    EXPECT_EQ(b.tangential_elastic_change, 0.0);  // the fast path has no tangential terms
    EXPECT_EQ(b.tangential_dissipation, 0.0);
  }
  EXPECT_LE(run.relative_residual(), tolerance);
}

struct HardCase {
  double alpha, restitution, friction;
  double tolerance;  // on |residual| / W_wall at dt
  double min_ratio;  // of the residuals at dt and dt/2
  double max_ratio;
};

void check_case(const HardCase& c) {
  const Simulation relaxed =
      relaxed_bicrystal(hard_scene(c.alpha, c.restitution), relaxation_steps);
  ASSERT_FALSE(relaxed.failure().has_value());
  const ShearSettings shear{shear_rate, c.friction};
  const BalancedShear coarse = shear_with_energy_balance(relaxed, shear, strain, default_time_step);
  expect_balance_closes(coarse, c.friction > 0.0, c.tolerance);
  const BalancedShear fine =
      shear_with_energy_balance(relaxed, shear, strain, default_time_step / 2);
  EXPECT_FALSE(fine.failure.has_value()) << describe(fine);
  EXPECT_EQ(fine.steps, 2 * coarse.steps);
  const double ratio = coarse.relative_residual() / fine.relative_residual();
  EXPECT_GE(ratio, c.min_ratio) << describe(coarse) << "\nat dt/2: " << describe(fine);
  EXPECT_LE(ratio, c.max_ratio) << describe(coarse) << "\nat dt/2: " << describe(fine);
}

TEST(HardEnergyBalance, StiffestContactsAlpha009) {
  check_case({0.09, 0.4, 0.1, 3e-6, 3.0, 5.0});
}

TEST(HardEnergyBalance, StrongestDampingE02Frictional) {
  check_case({0.05, 0.2, 0.1, 5e-4, 100.0, 1e5});
}

TEST(HardEnergyBalance, StrongestDampingE02Frictionless) {
  check_case({0.05, 0.2, 0.0, 3e-5, 3.0, 5.0});
}

TEST(HardEnergyBalance, FrequentSlipMu03) {
  check_case({0.05, 0.4, 0.3, 2e-4, 3.0, 5.0});
}

// The diagnostics observe without disturbing: with the balance on, the trajectory is the same
// bit for bit (the final half kick is applied after the balance has read the half-step
// velocities, with the pair loop's operations), for the frictional law and the fast path.
TEST(EnergyBalanceDiagnostics, LeaveTheTrajectoryUnchanged) {
  const Simulation relaxed = small_relaxed_crystal();
  for (const double friction : {0.0, 0.3}) {
    SCOPED_TRACE(friction);
    Simulation plain = relaxed, measured = relaxed;
    plain.start_shear({shear_rate, friction});
    measured.start_shear({shear_rate, friction});
    measured.enable_energy_balance(true);
    plain.advance(3000, 100);
    measured.advance(3000, 100);
    const Particles& a = plain.particles();
    const Particles& b = measured.particles();
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.x[i], b.x[i]) << "particle " << i;
      ASSERT_EQ(a.y[i], b.y[i]);
      ASSERT_EQ(a.vx[i], b.vx[i]);
      ASSERT_EQ(a.vy[i], b.vy[i]);
      ASSERT_EQ(a.omega[i], b.omega[i]);
    }
    EXPECT_EQ(plain.last_observables().sigma_xy, measured.last_observables().sigma_xy);
    EXPECT_GT(measured.energy_balance().wall_work, 0.0);
  }
}

// Switched on in the middle of a phase, the balance starts from the half-step velocities the
// last forces used (recovered by undoing the final half kick): its terms over the next steps
// equal the increments of a balance that has run since the phase began, to rounding (1e-9 of
// the wall work; the undone kick is exact to ~1e-16 relative). In shear (frictional) and in
// relaxation (frictionless, the wall free in x).
TEST(EnergyBalanceDiagnostics, SwitchedOnMidRunGivesTheSameIncrements) {
  const Simulation relaxed = small_relaxed_crystal();
  for (const bool shear : {true, false}) {
    SCOPED_TRACE(shear ? "shear, mu_p 0.3" : "relaxation");
    Simulation from_start = relaxed;
    if (shear) {
      from_start.start_shear({shear_rate, 0.3});
    } else {
      from_start.start_relaxation();
    }
    Simulation late = from_start;
    from_start.enable_energy_balance(true);
    from_start.advance(1500);
    late.advance(1500);
    const EnergyBalance first = from_start.energy_balance();
    late.enable_energy_balance(true);
    from_start.advance(1500);
    late.advance(1500);
    const EnergyBalance total = from_start.energy_balance();
    const EnergyBalance second = late.energy_balance();
    EXPECT_EQ(second.steps, 1500);
    const double scale = std::fabs(total.wall_work - first.wall_work) +
                         std::fabs(total.normal_damping - first.normal_damping);
    ASSERT_GT(scale, 0.0);
    const double tolerance = 1e-9 * scale;
    EXPECT_NEAR(second.wall_work, total.wall_work - first.wall_work, tolerance);
    EXPECT_NEAR(second.kinetic_change, total.kinetic_change - first.kinetic_change, tolerance);
    EXPECT_NEAR(second.normal_elastic_change,
                total.normal_elastic_change - first.normal_elastic_change, tolerance);
    EXPECT_NEAR(second.tangential_elastic_change,
                total.tangential_elastic_change - first.tangential_elastic_change, tolerance);
    EXPECT_NEAR(second.normal_damping, total.normal_damping - first.normal_damping, tolerance);
    EXPECT_NEAR(second.tangential_dissipation,
                total.tangential_dissipation - first.tangential_dissipation, tolerance);
  }
}

TEST(EnergyBalanceDiagnostics, AreOffByDefault) {
  Simulation simulation(small_crystal_scene());
  simulation.start_relaxation();
  EXPECT_FALSE(simulation.energy_balance_enabled());
  EXPECT_THROW(simulation.energy_balance(), std::logic_error);
  simulation.enable_energy_balance(true);
  EXPECT_TRUE(simulation.energy_balance_enabled());
  EXPECT_EQ(simulation.energy_balance().steps, 0);
  simulation.enable_energy_balance(false);
  EXPECT_THROW(simulation.energy_balance(), std::logic_error);
}

}  // namespace
}  // namespace orowan::kernel::test
