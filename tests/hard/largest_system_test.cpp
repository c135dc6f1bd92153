// The largest system at the highest rate: the (400,40) bicrystal (16 020 mobile
// particles), alpha 0.05, e 0.4, sheared at rate 3 /s (wall speed 0.1 m/s, v_d/v_s ~ 2.7),
// after a short relaxation (5000 steps), to a strain of 0.214 (8000 steps of 8.9e-6 s),
// frictionless (the fast path) and at mu_p 0.1.
//
// Checks: no blow-up (the detector watches every 1000 steps), the dissipations have their sign,
// and energy is conserved, W_wall = dK + dU_n + dU_t + D_n + D_t (kernel/energy_balance.hpp),
// to the O(dt^2) energy error of velocity Verlet. Measured |residual| / W_wall (dt, dt/2, dt/4):
//   mu_p 0:    1.26e-3, 3.15e-4, 7.7e-5   (ratios 4.0, 4.1; at strain 0.107: 4.5e-4, 1.1e-4,
//              2.8e-5)
//   mu_p 0.1:  6.8e-4, 1.6e-4, 4.2e-5   (ratios 4.2, 3.9)
// This is the hardest case for the integrator: rate 3 drives the fastest collisions, and the
// residual (almost all of it the trapezoid error of the Hertz work) is 25 to 2000 times that
// of the rate-1 cases (energy_balance_test.cpp). Tolerance: 3x the measured value at dt, i.e.
// 4e-3 (mu_p 0) and 2e-3 (mu_p 0.1). Leaving out dK, dU_n or D_n would leave >= 0.8% of
// W_wall (dK at mu_p 0.1, the smallest).

#include <gtest/gtest.h>

#include <optional>

#include "balanced_shear.hpp"
#include "kernel/simulation.hpp"

namespace orowan::kernel::test {
namespace {

constexpr double shear_rate = 3.0;
constexpr long shear_steps = 8000;
const double strain = shear_steps * shear_rate * Scene{}.time_step;  // 0.214

class LargestSystem : public ::testing::Test {
 protected:
  // Relaxed once for both tests.
  static void SetUpTestSuite() {
    Scene scene;
    scene.shape = BicrystalShape{400, 40, 0.05};
    relaxed_.emplace(relaxed_bicrystal(scene, 5000));
  }
  static void TearDownTestSuite() { relaxed_.reset(); }
  static std::optional<Simulation> relaxed_;
};
std::optional<Simulation> LargestSystem::relaxed_;

void expect_closed_balance(const BalancedShear& run, bool frictional, double tolerance) {
  SCOPED_TRACE(describe(run));
  EXPECT_FALSE(run.failure.has_value());
  EXPECT_EQ(run.balance.steps, shear_steps);
  EXPECT_GT(run.balance.wall_work, 0.0);
  EXPECT_GT(run.balance.normal_damping, 0.0);
  if (frictional) {
    EXPECT_GT(run.balance.tangential_dissipation, 0.0);
  } else {
    EXPECT_EQ(run.balance.tangential_dissipation, 0.0);
  }
  EXPECT_LE(run.relative_residual(), tolerance);
}

TEST_F(LargestSystem, HighestRateFrictionlessClosesTheBalance) {
  ASSERT_FALSE(relaxed_->failure().has_value());
  const BalancedShear run =
      shear_with_energy_balance(*relaxed_, {shear_rate, 0.0}, strain, Scene{}.time_step);
  expect_closed_balance(run, false, 4e-3);
}

TEST_F(LargestSystem, HighestRateFrictionalClosesTheBalance) {
  ASSERT_FALSE(relaxed_->failure().has_value());
  const BalancedShear run =
      shear_with_energy_balance(*relaxed_, {shear_rate, 0.1}, strain, Scene{}.time_step);
  expect_closed_balance(run, true, 2e-3);
}

}  // namespace
}  // namespace orowan::kernel::test
