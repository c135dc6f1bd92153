// Bad input is refused with std::invalid_argument whose message names the parameter (as the
// specification requires): odd N_y, alpha outside (0, 0.5), e outside (0, 1], negative or
// non-finite rates and friction, negative step counts, and a time step above the stability
// bound.
//
// The bound (kernel/stability.hpp) is a fifth of the linearised Hertz contact time at the
// lattice overlap alpha d, t_c = pi sqrt(m_eff / k_lin), k_lin = (3/2) k_n sqrt(alpha d); it is
// checked against that closed form (1e-12 relative) and against the physics it encodes: on the
// triangular lattice the stiffest mode has omega^2 = 6 k_lin / m, so velocity Verlet is stable
// below dt = 2 / omega = t_c / 2.72 and blows up above it. An undamped perturbed crystal
// (triangular_lattice.hpp) at the bound keeps its energy within 30% of the perturbation energy,
// stays bounded at 0.95 x the Verlet limit and blows up (the detector stops it) at 1.05 x.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "closed_forms.hpp"
#include "kernel/scene.hpp"
#include "kernel/simulation.hpp"
#include "kernel/stability.hpp"
#include "triangular_lattice.hpp"

namespace orowan::kernel::test {
namespace {

// Runs `check` and expects std::invalid_argument with `name` in its message.
template <class Check>
void expect_refused(const Check& check, const std::string& name) {
  try {
    check();
    ADD_FAILURE() << "accepted; expected an error naming '" << name << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(name), std::string::npos)
        << "message '" << error.what() << "' does not name '" << name << "'";
  }
}

TEST(Validation, DefaultsAreAccepted) {
  EXPECT_NO_THROW(validate(Scene{}));
  EXPECT_NO_THROW(validate(ShearSettings{}));
  EXPECT_NO_THROW(validate_step_count("shear_steps", 0));
  Scene edge;
  edge.restitution = 1.0;  // e = 1 is allowed
  edge.shape.alpha = 0.49;
  EXPECT_NO_THROW(validate(edge));
}

TEST(Validation, OddRowCountIsRefused) {
  for (const int rows : {41, 3, 1}) {
    Scene scene;
    scene.shape.rows = rows;
    expect_refused([&] { validate(scene); }, "N_y");
    expect_refused([&] { Simulation simulation(scene); }, "N_y");
  }
}

TEST(Validation, AlphaOutsideOpenIntervalIsRefused) {
  for (const double alpha : {0.0, -0.05, 0.5, 0.7, std::numeric_limits<double>::quiet_NaN()}) {
    Scene scene;
    scene.shape.alpha = alpha;
    expect_refused([&] { validate(scene, /*allow_unstable_time_step=*/true); }, "alpha");
  }
}

TEST(Validation, RestitutionOutsideHalfOpenIntervalIsRefused) {
  for (const double e : {0.0, -0.4, 1.0 + 1e-12, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
    Scene scene;
    scene.restitution = e;
    expect_refused([&] { validate(scene); }, "restitution");
  }
}

TEST(Validation, NegativeOrNonFiniteRatesAndFrictionAreRefused) {
  for (const double bad : {-1.0, -1e-12, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    ShearSettings rate;
    rate.shear_rate = bad;
    expect_refused([&] { validate(rate); }, "shear_rate");
    ShearSettings friction;
    friction.friction = bad;
    expect_refused([&] { validate(friction); }, "friction");
  }
  Simulation simulation(Scene{});
  expect_refused([&] { simulation.start_shear({-1.0, 0.1}); }, "shear_rate");
}

TEST(Validation, NegativeStepCountsAreRefused) {
  expect_refused([] { validate_step_count("relaxation_steps", -1); }, "relaxation_steps");
  expect_refused([] { validate_step_count("shear_steps", -100000); }, "shear_steps");
}

TEST(Validation, TimeStepAboveStabilityBoundIsRefused) {
  for (const double alpha : {0.02, 0.05, 0.09}) {
    Scene scene;
    scene.shape.alpha = alpha;
    const double bound = max_stable_time_step(scene.material, alpha);
    scene.time_step = 1.01 * bound;
    expect_refused([&] { validate(scene); }, "time_step");
    EXPECT_NO_THROW(validate(scene, /*allow_unstable_time_step=*/true));
    scene.time_step = 0.99 * bound;
    EXPECT_NO_THROW(validate(scene));
    scene.time_step = -1e-6;
    expect_refused([&] { validate(scene, /*allow_unstable_time_step=*/true); }, "time_step");
  }
}

TEST(Validation, StabilityBoundIsAFifthOfTheLatticeContactTime) {
  const Material material;
  for (const double alpha : {0.02, 0.05, 0.09, 0.3}) {
    const double tangent_stiffness =
        1.5 * normal_stiffness(material) * std::sqrt(alpha * material.diameter);
    const double contact_time =
        std::numbers::pi * std::sqrt(pair_mass(material) / tangent_stiffness);
    EXPECT_NEAR(max_stable_time_step(material, alpha) / (contact_time / 5.0), 1.0, 1e-12);
  }
  // The values quoted in stability.hpp, and the default dt below them.
  EXPECT_NEAR(max_stable_time_step(material, 0.05), 2.72e-5, 0.005e-5);
  EXPECT_NEAR(max_stable_time_step(material, 0.09), 2.34e-5, 0.005e-5);
  EXPECT_LT(Scene{}.time_step, max_stable_time_step(material, 0.09));
}

struct StabilityRun {
  bool failed = false;
  double max_energy_deviation = 0.0;  // max |E - E(0)| / K(0)
};

StabilityRun run_undamped_crystal(double time_step, long steps) {
  Scene scene;
  scene.time_step = time_step;
  const double d = scene.material.diameter;
  const double alpha = 0.05;
  Lattice lattice = triangular_lattice(20, 8, (1.0 - alpha) * d, d);
  Particles& p = lattice.particles;
  for (std::size_t i = p.mobile_begin; i < p.mobile_end; ++i) {
    p.vx[i] = 1e-3 * std::sin(1.7 * static_cast<double>(i));
    p.vy[i] = 1e-3 * std::cos(2.3 * static_cast<double>(i));
  }
  Simulation simulation(scene, std::move(p), lattice.box);
  simulation.disable_damping(true);
  simulation.start_frozen();
  const double initial_total =
      simulation.last_observables().kinetic_energy + simulation.last_observables().elastic_energy;
  const double initial_kinetic = simulation.last_observables().kinetic_energy;
  StabilityRun run;
  simulation.advance(steps, 10, [&](const Observables& o) {
    run.max_energy_deviation =
        std::max(run.max_energy_deviation,
                 std::fabs(o.kinetic_energy + o.elastic_energy - initial_total) / initial_kinetic);
  });
  run.failed = simulation.failure().has_value();
  return run;
}

TEST(Validation, StabilityBoundKeepsVerletStable) {
  const Material material;
  const double alpha = 0.05;
  const double bound = max_stable_time_step(material, alpha);
  // At the bound (omega_max dt = 1.09) the shadow-energy fluctuation is ~(omega dt)^2 / 8 = 15%
  // of K(0).
  const StabilityRun at_bound = run_undamped_crystal(bound, 20000);
  EXPECT_FALSE(at_bound.failed);
  EXPECT_LT(at_bound.max_energy_deviation, 0.3);
  // The Verlet limit 2 / omega_max = t_c / 2.72 is sharp to 5%: bounded just below, blow-up
  // just above.
  const double verlet_limit = 5.0 * bound / 2.72;
  const StabilityRun below = run_undamped_crystal(0.95 * verlet_limit, 20000);
  EXPECT_FALSE(below.failed);
  EXPECT_LT(below.max_energy_deviation, 10.0);
  const StabilityRun above = run_undamped_crystal(1.05 * verlet_limit, 20000);
  EXPECT_TRUE(above.failed || above.max_energy_deviation > 1e3);
}

}  // namespace
}  // namespace orowan::kernel::test
