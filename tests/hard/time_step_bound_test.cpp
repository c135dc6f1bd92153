// The time-step bound of kernel/stability.hpp at its edge: scene validation
// (kernel/scene.cpp) accepts dt exactly at the bound and refuses dt 1% above it with a message
// that names the bound and its value; and a bicrystal relaxed and sheared AT the bound (3.05 x
// the study's dt at alpha 0.05, 2.63 x at alpha 0.09) stays stable and conserves energy.
//
// Reference for the run: conservation of energy, W_wall = dK + dU_n + D_n (frictionless,
// kernel/energy_balance.hpp), to the O(dt^2) energy error of velocity Verlet. Measured
// |residual| / W_wall for the (40,8) crystal at the bound, 5000 relaxation and 5000 shear steps
// at rate 1: 3.5e-5 (alpha 0.05) and 2.6e-4 (alpha 0.09), against 3.7e-6 at dt = 8.9e-6 s
// (alpha 0.05): (3.05)^2 x, the dt^2 scaling. Tolerance 1e-3 (~4x the larger).
// Frictionless only: with friction the bound for the spins of stick contacts is lower
// (max_stable_spin_time_step, 1.2e-5 s at e 0.4), and at this bound the spins ring.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "balanced_shear.hpp"
#include "kernel/scene.hpp"
#include "kernel/simulation.hpp"
#include "kernel/stability.hpp"

namespace orowan::kernel::test {
namespace {

Scene scene_at(double alpha, double time_step) {
  Scene scene;
  scene.shape = BicrystalShape{40, 8, alpha};
  scene.time_step = time_step;
  return scene;
}

TEST(TimeStepBound, AcceptedAtTheBoundRefusedOnePercentAbove) {
  for (const double alpha : {0.05, 0.09}) {
    SCOPED_TRACE(alpha);
    const double bound = max_stable_time_step(Material{}, alpha);
    EXPECT_NO_THROW(validate(scene_at(alpha, bound)));
    try {
      validate(scene_at(alpha, 1.01 * bound));
      ADD_FAILURE() << "dt = 1.01 x the bound was accepted";
    } catch (const std::invalid_argument& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("stability bound"), std::string::npos) << message;
      EXPECT_NE(message.find(fmt::format("{:.4g}", bound)), std::string::npos) << message;
    }
  }
}

TEST(TimeStepBound, ShearAtTheBoundIsStableAndConservesEnergy) {
  for (const double alpha : {0.05, 0.09}) {
    SCOPED_TRACE(alpha);
    const double bound = max_stable_time_step(Material{}, alpha);
    const Scene scene = scene_at(alpha, bound);
    ASSERT_NO_THROW(validate(scene));
    const Simulation relaxed = relaxed_bicrystal(scene, 5000);
    ASSERT_FALSE(relaxed.failure().has_value()) << relaxed.failure()->reason;
    const double strain = 5000 * bound;  // rate 1
    const BalancedShear run = shear_with_energy_balance(relaxed, {1.0, 0.0}, strain, bound);
    SCOPED_TRACE(describe(run));
    EXPECT_FALSE(run.failure.has_value());
    EXPECT_EQ(run.steps, 5000);
    EXPECT_GT(run.balance.normal_damping, 0.0);
    EXPECT_LE(run.relative_residual(), 1e-3);
  }
}

}  // namespace
}  // namespace orowan::kernel::test
