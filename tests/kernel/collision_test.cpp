// Head-on collisions of two spheres driven by the kernel, against an independent RK4
// integration of the same force law (hertz_collision_reference.hpp) and against the Hertz
// closed-form contact time.
//
// References and tolerances:
//  - restitution at nominal e in {0.2, ..., 1.0}: the RK4 reference, |difference| <= 1e-3 at
//    dt = 8.9e-8 s (~3000 steps per contact). Velocity Verlet with the velocity-dependent Tsuji
//    force converges to first order in dt, and the error depends on where contact onset falls
//    between steps: measured |error| <= 2.6e-2 at the production dt 8.9e-6 s (e = 0.2, ~30
//    steps per contact), <= 2.4e-3 at 8.9e-7 s, <= 1.8e-4 at 8.9e-8 s. A finer run at 2.9e-8 s
//    must be within 1e-4 relative (measured <= 4.5e-5): the kernel converges to the law itself.
//  - contact time at e = 1 (kappa(1) = 3e-4): Hertz t_c = 2.8682 (m_eff^2/(R_eff E_eff^2 v))^{1/5}
//    to 1e-3 relative at dt = 8.9e-7 s (t_c/dt = 300). Touch and release are interpolated
//    linearly in r between steps (error O((dt/t_c)^2) ~ 1e-5), the Verlet trajectory error is
//    O((dt/t_c)^2), and the residual damping lengthens the contact by 4e-5 (reference), while
//    miscounting the contact by one step is 3.3e-3 and fails.
//  - the documented consequence of the sqrt(2)-free Tsuji damping (docs/lammps.md, LAMMPS 2021):
//    the true restitution of nominal 0.4 is 0.5295 (LAMMPS converged in dt; independent
//    integration 0.529558) and of nominal 0.8 is 0.853383; nominal 0.5 gives about 0.62.

#include <gtest/gtest.h>

#include <cmath>

#include "closed_forms.hpp"
#include "hertz_collision_reference.hpp"
#include "kernel/tsuji_damping.hpp"
#include "two_spheres.hpp"

namespace orowan::kernel::test {
namespace {

constexpr double approach_speed = 0.1;     // [m/s], relative; the restitution does not depend on it
constexpr double fine_time_step = 8.9e-8;  // [s]
constexpr double finest_time_step = 2.9e-8;   // [s]
constexpr double contact_time_step = 8.9e-7;  // [s]
constexpr int reference_steps = 100000;       // RK4 steps per contact

CollisionLaw reference_law(const Material& material, double nominal_restitution) {
  return CollisionLaw{pair_mass(material), normal_stiffness(material),
                      tsuji_kappa(nominal_restitution)};
}

struct MeasuredCollision {
  double restitution = 0.0;
  double contact_time = 0.0;
};

// Sphere 0 moves in +x at v/2, sphere 1 in -x at v/2; they start 0.01 d apart.
MeasuredCollision kernel_collision(double nominal_restitution, double time_step) {
  Scene scene;
  scene.restitution = nominal_restitution;
  scene.time_step = time_step;
  const double d = scene.material.diameter;
  const double start_distance = 1.01 * d;
  Simulation simulation = two_sphere_simulation(
      scene, {50 * d - start_distance / 2, 50 * d, 0.5 * approach_speed, 0, 0},
      {50 * d + start_distance / 2, 50 * d, -0.5 * approach_speed, 0, 0});
  simulation.start_frozen();
  const double expected_time = hertz_contact_time(scene.material, approach_speed);
  const KernelCollision run =
      run_collision(simulation, static_cast<long>(20 * expected_time / time_step) + 1000);
  EXPECT_TRUE(run.separated) << "nominal e " << nominal_restitution;
  const Particles& p = simulation.particles();
  return {(p.vx[1] - p.vx[0]) / approach_speed, run.contact_time};
}

TEST(Collision, ReferenceIntegrationIsConverged) {
  const Material material;
  for (const double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const CollisionLaw law = reference_law(material, e);
    const CollisionOutcome coarse = integrate_collision(law, approach_speed, reference_steps);
    const CollisionOutcome fine = integrate_collision(law, approach_speed, 4 * reference_steps);
    EXPECT_NEAR(coarse.restitution, fine.restitution, 2e-7) << "nominal e " << e;
    EXPECT_NEAR(coarse.contact_time / fine.contact_time, 1.0, 2e-7);
  }
  // The independent integration quoted in docs/lammps.md (6 digits).
  EXPECT_NEAR(integrate_collision(reference_law(material, 0.4), approach_speed, reference_steps)
                  .restitution,
              0.529558, 1e-6);
  EXPECT_NEAR(integrate_collision(reference_law(material, 0.8), approach_speed, reference_steps)
                  .restitution,
              0.853383, 1e-6);
  // At e = 1 (kappa 3e-4) the reference itself reproduces the Hertz contact time.
  EXPECT_NEAR(integrate_collision(reference_law(material, 1.0), approach_speed, reference_steps)
                      .contact_time /
                  hertz_contact_time(material, approach_speed),
              1.0, 1e-3);
}

TEST(Collision, RestitutionMatchesReferenceIntegration) {
  const Material material;
  for (const double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const double reference =
        integrate_collision(reference_law(material, e), approach_speed, reference_steps)
            .restitution;
    const MeasuredCollision measured = kernel_collision(e, fine_time_step);
    EXPECT_NEAR(measured.restitution, reference, 1e-3) << "nominal e " << e;
  }
}

TEST(Collision, RestitutionConvergesToReferenceIntegration) {
  const Material material;
  for (const double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const double reference =
        integrate_collision(reference_law(material, e), approach_speed, reference_steps)
            .restitution;
    const MeasuredCollision measured = kernel_collision(e, finest_time_step);
    EXPECT_NEAR(measured.restitution / reference, 1.0, 1e-4) << "nominal e " << e;
  }
}

TEST(Collision, ContactTimeAtUnitRestitutionIsHertzian) {
  const Material material;
  const double hertz = hertz_contact_time(material, approach_speed);
  // The textbook constant 2.868 (R_eff = d/4, E_eff = E/(2(1-nu^2))) agrees with the exact one.
  const double nu = material.poisson_ratio;
  const double effective_modulus = material.youngs_modulus / (2.0 * (1.0 - nu * nu));
  const double textbook =
      2.868 *
      std::pow(pair_mass(material) * pair_mass(material) /
                   (material.diameter / 4 * effective_modulus * effective_modulus * approach_speed),
               0.2);
  EXPECT_NEAR(textbook / hertz, 1.0, 1e-4);
  const MeasuredCollision measured = kernel_collision(1.0, contact_time_step);
  EXPECT_NEAR(measured.contact_time / hertz, 1.0, 1e-3);
}

TEST(Collision, TrueRestitutionExceedsNominal) {
  // Converged LAMMPS (docs/lammps.md): 0.5295 for nominal 0.4; the study: about 0.62 for 0.5.
  EXPECT_NEAR(kernel_collision(0.4, fine_time_step).restitution, 0.5295, 1e-3);
  EXPECT_NEAR(kernel_collision(0.5, fine_time_step).restitution, 0.62, 1e-2);
  EXPECT_NEAR(kernel_collision(0.8, fine_time_step).restitution, 0.8534, 1e-3);
}

}  // namespace
}  // namespace orowan::kernel::test
