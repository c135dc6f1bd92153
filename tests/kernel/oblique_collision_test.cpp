// Oblique collisions of two frictional spheres, against the impulse-momentum closed forms of a
// rigid-sphere impact with Coulomb friction in the gross-sliding regime.
//
// Sphere 0 (left) and sphere 1 (right) meet with their line of centres along x (n = -x from 1
// to 0), relative velocity g = v_0 - v_1 = (v_n, u), spin omega_0 on sphere 0 (0 unless stated)
// and none on sphere 1. The slip of 0 relative to 1 at the contact point is
// s = u + (d/2)(omega_0 + omega_1). With the tangential impulse J_t on 0 (along y; -J_t on 1),
// whatever the tangential law:
//   relative tangential speed: Delta u = 2 J_t / m
//   spins (both the same):     Delta omega = (d/2) J_t / I,   I = m d^2 / 10,
//                              so Delta omega = (5/4) Delta u / (d/2)
//   slip:                      Delta s = 2 J_t / m + 2 (d/2)^2 J_t / I = 7 J_t / m.
// If the contact slides throughout, the friction force on 0 is -mu_p |F_n| along y, so with
// A = int |F_n| dt (A / J_n from the RK4 reference, hertz_collision_reference.hpp, times the
// measured normal impulse J_n):
//   J_t = -mu_p A,   tangential restitution beta = -s_out / s_in = 7 mu_p A / (m s_in) - 1.
// Sliding throughout requires s_out > 0, i.e. s_in > 7 mu_p A / m = (7/2) mu_p (A/J_n)(1 + e) v_n;
// the impacts below are at 2x and 5x that slip. The Mindlin spring does not re-stick a contact
// sliding this fast: while loading, the trial force outgrows the cap as long as
// k_t u > mu_p k_n v_n; while unloading the cap (xi^{3/2}) falls faster than the spring force
// (xi^{1/2}).
//
// The closed forms hold for an undamped tangential law, i.e. nominal e = 1 (kappa 3e-4). With
// Tsuji damping in the tangential force (LAMMPS `tangential mindlin NULL 1.0`, eta_t = eta_n)
// the slip reset h = -(F_t + eta v_t)/(k_t sqrt(xi)) stores the damping force in the spring
// while eta |v_t| > mu_p |F_n| (always so at first touch, where F_n -> 0 faster than eta), and
// as xi grows that stored displacement pushes the trial force below the cap: a fast-sliding
// damped contact delivers less than mu_p A. For e = 0.4 only the Coulomb bound and the
// impulse-momentum relations are asserted.
//
// Tolerance 1e-3 relative. The closed forms assume a fixed normal; the kernel's normal turns by
// the tangential travel u t_c / d <= 3e-4 rad during the contact (v_n = 1e-5 m/s, t_c = 1.7 ms),
// which leaks a fraction ~(u t_c / 2d) / mu_p <= 3e-4 of the normal impulse into the
// tangential one; the torque's lever arm d/2 - xi/2 differs from d/2 by < 1e-4; the kernel's
// A/J_n converges to the reference's at O(dt) (dt = 8.9e-7 s, ~1900 steps per contact).

#include <gtest/gtest.h>

#include <cmath>

#include "closed_forms.hpp"
#include "hertz_collision_reference.hpp"
#include "kernel/tsuji_damping.hpp"
#include "two_spheres.hpp"

namespace orowan::kernel::test {
namespace {

constexpr double normal_speed = 1e-5;  // v_n [m/s]
constexpr double time_step = 8.9e-7;   // [s]

struct ObliqueOutcome {
  double normal_impulse = 0.0;           // J_n = -m Delta v_0x [N s]
  double absolute_impulse = 0.0;         // sum |F_n| dt along the current normal [N s]
  double tangential_impulse = 0.0;       // sum F_t dt along the current tangent (+y at touch) [N s]
  double max_force_ratio = 0.0;          // largest |F_t| / (mu_p |F_n|) of a touching step
  double delta_u = 0.0;                  // change of v_0y - v_1y [m/s]
  double omega_0 = 0.0, omega_1 = 0.0;   // spins after impact [rad/s]
  double slip_in = 0.0, slip_out = 0.0;  // s before and after [m/s]
};

// Places the spheres so that, moving freely, they touch after 100 steps exactly on the x axis;
// sphere 0 may spin at `spin_0` [rad/s].
ObliqueOutcome oblique_collision(double restitution, double friction, double tangential_speed,
                                 double spin_0 = 0.0) {
  Scene scene;
  scene.restitution = restitution;
  scene.time_step = time_step;
  const Material& material = scene.material;
  const double d = material.diameter;
  const double approach_time = 100 * time_step;
  const double start_dx = d + normal_speed * approach_time;
  const double start_dy = tangential_speed * approach_time;
  Simulation simulation = two_sphere_simulation(
      scene,
      {50 * d - start_dx / 2, 50 * d - start_dy / 2, normal_speed / 2, tangential_speed / 2,
       spin_0},
      {50 * d + start_dx / 2, 50 * d + start_dy / 2, -normal_speed / 2, -tangential_speed / 2, 0});
  simulation.start_shear({/*shear_rate=*/0.0, friction});  // no walls: only mu_p matters
  const Particles& p = simulation.particles();
  ObliqueOutcome out;
  // With two particles the force on sphere 0 is the pair force; split it in the current frame.
  const auto accumulate = [&] {
    const double dx = p.x[0] - p.x[1], dy = p.y[0] - p.y[1];
    const double r = std::hypot(dx, dy);
    if (r >= d) return;
    const double nx = dx / r, ny = dy / r;
    const double normal_force = p.fx[0] * nx + p.fy[0] * ny;
    const double tangential_force = p.fx[0] * ny - p.fy[0] * nx;  // along (ny, -nx), +y at touch
    out.absolute_impulse += std::fabs(normal_force) * time_step;
    out.tangential_impulse += tangential_force * time_step;
    if (friction > 0.0) {
      out.max_force_ratio = std::max(
          out.max_force_ratio, std::fabs(tangential_force) / (friction * std::fabs(normal_force)));
    }
  };
  const KernelCollision run = run_collision(
      simulation, static_cast<long>(20 * hertz_contact_time(material, normal_speed) / time_step),
      accumulate);
  EXPECT_TRUE(run.separated);
  const double m = sphere_mass(material);
  out.normal_impulse = -m * (p.vx[0] - normal_speed / 2);
  out.delta_u = (p.vy[0] - p.vy[1]) - tangential_speed;
  out.omega_0 = p.omega[0];
  out.omega_1 = p.omega[1];
  out.slip_in = tangential_speed + 0.5 * d * spin_0;
  out.slip_out = (p.vy[0] - p.vy[1]) + 0.5 * d * (p.omega[0] + p.omega[1]);
  return out;
}

CollisionOutcome head_on_reference(const Material& material, double restitution) {
  return integrate_collision(
      {pair_mass(material), normal_stiffness(material), tsuji_kappa(restitution)}, normal_speed,
      100000);
}

TEST(ObliqueCollision, GrossSlidingMatchesImpulseMomentum) {
  const Material material;
  const double m = sphere_mass(material);
  const double inertia = sphere_inertia(material);
  const double radius = 0.5 * material.diameter;
  const double restitution = 1.0;
  const CollisionOutcome reference = head_on_reference(material, restitution);
  const double impulse_ratio = reference.absolute_impulse / reference.normal_impulse;
  for (const double friction : {0.1, 0.5}) {
    for (const double margin : {2.0, 5.0}) {
      const double tangential_speed =
          margin * 3.5 * friction * impulse_ratio * (1 + reference.restitution) * normal_speed;
      const ObliqueOutcome o = oblique_collision(restitution, friction, tangential_speed);
      const double tangential_impulse = -friction * impulse_ratio * o.normal_impulse;
      const double expected_delta_u = 2 * tangential_impulse / m;
      const double expected_omega = radius * tangential_impulse / inertia;
      const double expected_beta =
          7 * friction * impulse_ratio * o.normal_impulse / (m * tangential_speed) - 1;
      SCOPED_TRACE(testing::Message() << "mu_p " << friction << " margin " << margin);
      EXPECT_NEAR(o.delta_u / expected_delta_u, 1.0, 1e-3);
      EXPECT_NEAR(o.omega_0 / expected_omega, 1.0, 1e-3);
      EXPECT_NEAR(o.omega_1 / expected_omega, 1.0, 1e-3);
      EXPECT_LT(expected_omega, 0.0);  // friction on 0's +x side points along -y
      const double beta = -o.slip_out / o.slip_in;
      EXPECT_NEAR(beta, expected_beta, 1e-3);
      EXPECT_NEAR(beta, 1.0 / margin - 1.0, 2e-3);  // the slip left by the chosen margin
    }
  }
}

// A spinning sphere hitting a resting one head-on (u = 0, slip s = (d/2) omega_0 > 0): the
// same closed forms with the slip coming from the spin. Friction deflects sphere 0 towards -y
// and sphere 1 towards +y, slows omega_0 and spins sphere 1 the other way (both spins change by
// (d/2) J_t / I < 0): this fixes the sign with which spin enters the slip.
TEST(ObliqueCollision, SpinningSphereIsDeflectedBySlidingFriction) {
  const Material material;
  const double m = sphere_mass(material);
  const double inertia = sphere_inertia(material);
  const double radius = 0.5 * material.diameter;
  const CollisionOutcome reference = head_on_reference(material, 1.0);
  const double impulse_ratio = reference.absolute_impulse / reference.normal_impulse;
  const double friction = 0.3;
  const double slip =
      3.0 * 3.5 * friction * impulse_ratio * (1 + reference.restitution) * normal_speed;
  const double spin_0 = slip / radius;
  const ObliqueOutcome o = oblique_collision(1.0, friction, 0.0, spin_0);
  const double tangential_impulse = -friction * impulse_ratio * o.normal_impulse;
  EXPECT_LT(o.delta_u, 0.0);  // v_0y - v_1y < 0: 0 deflected to -y, 1 to +y
  EXPECT_NEAR(o.delta_u / (2 * tangential_impulse / m), 1.0, 1e-3);
  EXPECT_NEAR((o.omega_0 - spin_0) / (radius * tangential_impulse / inertia), 1.0, 1e-3);
  EXPECT_NEAR(o.omega_1 / (radius * tangential_impulse / inertia), 1.0, 1e-3);
  EXPECT_LT(o.omega_1, 0.0);
  EXPECT_NEAR(-o.slip_out / o.slip_in, 1.0 / 3.0 - 1.0, 2e-3);
}

// Damped tangential law (e = 0.4): whatever the history does, the friction force never exceeds
// the Coulomb cap, the tangential impulse opposes the slip and stays within mu_p A, and spins
// and tangential velocities obey the impulse-momentum relation Delta omega = (5/4) Delta u / R.
TEST(ObliqueCollision, DampedSlidingObeysCoulombBoundAndImpulseMomentum) {
  const Material material;
  const double radius = 0.5 * material.diameter;
  for (const double friction : {0.1, 0.5}) {
    for (const double slip_over_normal : {10.0, 60.0}) {
      const ObliqueOutcome o =
          oblique_collision(0.4, friction, slip_over_normal * friction * normal_speed);
      SCOPED_TRACE(testing::Message()
                   << "mu_p " << friction << " u / (mu_p v_n) " << slip_over_normal);
      EXPECT_LE(o.max_force_ratio, 1.0 + 1e-12);
      EXPECT_LT(o.tangential_impulse, 0.0);
      EXPECT_LE(-o.tangential_impulse, friction * o.absolute_impulse * (1.0 + 1e-12));
      EXPECT_NEAR(o.omega_0 / (1.25 * o.delta_u / radius), 1.0, 1e-3);
      EXPECT_EQ(o.omega_1, o.omega_0);
      EXPECT_NEAR(o.delta_u / (2 * o.tangential_impulse / sphere_mass(material)), 1.0, 1e-3);
    }
  }
}

// Without friction the same impact leaves tangential motion and spins untouched.
TEST(ObliqueCollision, FrictionlessImpactKeepsTangentialMotion) {
  const ObliqueOutcome o = oblique_collision(0.4, 0.0, 3 * normal_speed);
  EXPECT_EQ(o.omega_0, 0.0);
  EXPECT_EQ(o.omega_1, 0.0);
  // Only the rotation of the normal (<= 1e-4 rad here) couples the normal impulse into y.
  EXPECT_NEAR(o.delta_u / (3 * normal_speed), 0.0, 1e-3);
}

}  // namespace
}  // namespace orowan::kernel::test
