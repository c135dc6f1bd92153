// Two spheres at a static overlap: the Hertz normal force and the Mindlin tangential spring
// against their closed forms (closed_forms.hpp, from the scene's specification / Johnson 1985).
//
//   F_n = k_n xi^{3/2},            k_n = E sqrt(d) / (3 (1 - nu^2))
//   F_t = -k_t sqrt(xi) h,         k_t = E sqrt(d) / ((1 + nu)(2 - nu))
//   h  += v_t dt (history update), F_t = -(k_t sqrt(xi) dt + eta) v_t after one update from 0,
//   eta = kappa(e) sqrt(m_eff k_n sqrt(xi)),  torque on both = -(d/2 - xi/2) (n x F_t).z
//
// Tolerance 1e-12 relative: the kernel and the closed form differ only by the rounding of a
// handful of operations (~1e-15 each) amplified by d/xi <= 1e4 where xi = d - r is formed.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "closed_forms.hpp"
#include "kernel/hertz_mindlin_tsuji.hpp"
#include "kernel/tsuji_damping.hpp"
#include "two_spheres.hpp"

namespace orowan::kernel::test {
namespace {

constexpr double relative_tolerance = 1e-12;

// The stiffness LAMMPS reports for E = 1e6, nu = 0.45, d = 1e-3 (docs/lammps.md, measured with the
// Debian lmp): an external check of the closed form itself.
TEST(StaticOverlap, NormalStiffnessEqualsLammps) {
  const Material material;
  EXPECT_NEAR(normal_stiffness(material), 13217.46148451, 1e-8);
  EXPECT_NEAR(hertz_stiffness(material) / normal_stiffness(material), 1.0, relative_tolerance);
  EXPECT_NEAR(mindlin_stiffness(material) / tangential_stiffness(material), 1.0,
              relative_tolerance);
}

// Through the whole Simulation (neighbour list, pair loop, scatter): at rest the force is the
// elastic Hertz force along the line of centres, equal and opposite on the two spheres.
TEST(StaticOverlap, HertzNormalForceThroughSimulation) {
  Scene scene;
  const double d = scene.material.diameter;
  const double k_n = normal_stiffness(scene.material);
  for (const double overlap_fraction : {1e-4, 1e-3, 1e-2, 0.05, 0.1, 0.2}) {
    for (const double angle : {0.0, 0.3, 1.0, 2.5}) {
      const double r = (1.0 - overlap_fraction) * d;
      const double cx = 50.0 * d, cy = 50.0 * d;
      const SphereState a{cx - 0.5 * r * std::cos(angle), cy - 0.5 * r * std::sin(angle), 0, 0, 0};
      const SphereState b{cx + 0.5 * r * std::cos(angle), cy + 0.5 * r * std::sin(angle), 0, 0, 0};
      Simulation simulation = two_sphere_simulation(scene, a, b);
      simulation.start_frozen();
      // The stored positions, not r, define the overlap (their difference rounds).
      const double dx = a.x - b.x, dy = a.y - b.y;
      const double distance = std::hypot(dx, dy);
      const double xi = d - distance;
      const double expected = k_n * xi * std::sqrt(xi);
      const Particles& p = simulation.particles();
      // Force on sphere 0 from 1 points along n = (r_0 - r_1)/r (repulsive).
      EXPECT_NEAR(p.fx[0] / (expected * dx / distance), 1.0, relative_tolerance)
          << "xi/d " << overlap_fraction << " angle " << angle;
      EXPECT_NEAR(std::hypot(p.fx[0], p.fy[0]) / expected, 1.0, relative_tolerance);
      EXPECT_EQ(p.fx[1], -p.fx[0]);
      EXPECT_EQ(p.fy[1], -p.fy[0]);
      if (angle != 0.0) {
        EXPECT_NEAR(p.fy[0] / (expected * dy / distance), 1.0, relative_tolerance);
      }
      // Elastic energy (2/5) k_n xi^{5/2}, whose derivative is the force above.
      EXPECT_NEAR(
          simulation.last_observables().elastic_energy / (0.4 * k_n * xi * xi * std::sqrt(xi)), 1.0,
          relative_tolerance);
    }
  }
}

// The frictional law evaluated directly on a static overlap with a given history h.
struct TangentialCase {
  Material material;
  double overlap;  // xi [m]
  double angle;    // direction of n [rad]
  double restitution;
  double friction;
  double time_step;

  double nx() const { return std::cos(angle); }
  double ny() const { return std::sin(angle); }
  // Unit tangent t = z x n.
  double tx() const { return -ny(); }
  double ty() const { return nx(); }
  HertzMindlinTsuji law() const {
    return HertzMindlinTsuji{make_contact_constants(material, restitution, friction, time_step)};
  }
  PairInput at_rest() const {
    const double r = material.diameter - overlap;
    return PairInput{r * nx(), r * ny(), 0.0, 0.0, 0.0};
  }
  double normal_force() const { return normal_stiffness(material) * overlap * std::sqrt(overlap); }
  double spring() const { return tangential_stiffness(material) * std::sqrt(overlap); }
  double damping() const {
    return tsuji_kappa(restitution) *
           std::sqrt(pair_mass(material) * normal_stiffness(material) * std::sqrt(overlap));
  }
};

// The law on one pair whose history (hx, hy) it reads and updates.
PairOutput evaluate(const HertzMindlinTsuji& law, PairInput k, double& hx, double& hy,
                    bool update_history) {
  k.history_x = hx;
  k.history_y = hy;
  const PairOutput out = law.evaluate(k, update_history);
  hx = out.history_x;
  hy = out.history_y;
  return out;
}

std::vector<TangentialCase> tangential_cases() {
  std::vector<TangentialCase> cases;
  for (const double fraction : {1e-3, 0.01, 0.05, 0.1}) {
    for (const double angle : {0.0, 0.7, 2.0}) {
      cases.push_back({Material{}, fraction * 1e-3, angle, 0.4, 0.5, 8.9e-6});
    }
  }
  return cases;
}

// Given history h = s t (below the Coulomb cap), no motion, no history update:
// F = F_n n - k_t sqrt(xi) s t, history unchanged, torque -(d/2 - xi/2)(n x F_t).
TEST(StaticOverlap, MindlinSpringOnGivenHistory) {
  for (const TangentialCase& c : tangential_cases()) {
    // Tangential force 10% of F_n, well below mu_p F_n = 50%.
    const double s = 0.1 * c.normal_force() / c.spring();
    double hx = s * c.tx(), hy = s * c.ty();
    const PairOutput f = evaluate(c.law(), c.at_rest(), hx, hy, /*update_history=*/false);
    const double along_t = f.fx * c.tx() + f.fy * c.ty();
    const double along_n = f.fx * c.nx() + f.fy * c.ny();
    const double expected_t = -c.spring() * s;
    EXPECT_NEAR(along_t / expected_t, 1.0, relative_tolerance) << c.overlap << " " << c.angle;
    EXPECT_NEAR(along_n / c.normal_force(), 1.0, relative_tolerance);
    // Unchanged up to rounding: the kernel stores h in the contact frame (n, t) and rotates it
    // back, which may move its last bits (a few ulp of s).
    EXPECT_NEAR(hx, s * c.tx(), 1e-14 * s);
    EXPECT_NEAR(hy, s * c.ty(), 1e-14 * s);
    // n x F_t = (n x t) F.t = F.t (n x t = +z).
    const double arm = 0.5 * c.material.diameter - 0.5 * c.overlap;
    EXPECT_NEAR(f.torque / (-arm * expected_t), 1.0, relative_tolerance);
    EXPECT_NEAR(f.overlap / c.overlap, 1.0, relative_tolerance);
  }
}

// One history update from h = 0 at tangential sliding speed v_t (relative velocity of i with
// respect to j along t, no spin): h = v_t dt and F_t = -(k_t sqrt(xi) dt + eta) v_t.
TEST(StaticOverlap, HistoryIncrementAndTangentialDamping) {
  for (const TangentialCase& c : tangential_cases()) {
    const double expected_magnitude = 0.2 * c.normal_force();  // below mu_p F_n
    const double v_t = expected_magnitude / (c.spring() * c.time_step + c.damping());
    PairInput k = c.at_rest();
    k.dvx = v_t * c.tx();
    k.dvy = v_t * c.ty();
    double hx = 0.0, hy = 0.0;
    const PairOutput f = evaluate(c.law(), k, hx, hy, /*update_history=*/true);
    EXPECT_NEAR((hx * c.tx() + hy * c.ty()) / (v_t * c.time_step), 1.0, relative_tolerance);
    EXPECT_NEAR((hx * c.nx() + hy * c.ny()) / (v_t * c.time_step), 0.0, relative_tolerance);
    const double along_t = f.fx * c.tx() + f.fy * c.ty();
    EXPECT_NEAR(along_t / -expected_magnitude, 1.0, relative_tolerance);
  }
}

// Spin enters the slip: the contact point of i moves at v_i - (d/2) omega_i t, that of j at
// v_j + (d/2) omega_j t, so the slip of i relative to j is -(d/2)(omega_i + omega_j) t.
TEST(StaticOverlap, SpinEntersTheTangentialVelocity) {
  for (const TangentialCase& c : tangential_cases()) {
    const double expected_magnitude = 0.2 * c.normal_force();
    const double v_t = expected_magnitude / (c.spring() * c.time_step + c.damping());
    PairInput k = c.at_rest();
    k.spin_sum = -v_t / (0.5 * c.material.diameter);  // slip +v_t along t
    double hx = 0.0, hy = 0.0;
    const PairOutput f = evaluate(c.law(), k, hx, hy, /*update_history=*/true);
    EXPECT_NEAR((hx * c.tx() + hy * c.ty()) / (v_t * c.time_step), 1.0, relative_tolerance);
    EXPECT_NEAR((f.fx * c.tx() + f.fy * c.ty()) / -expected_magnitude, 1.0, relative_tolerance);
  }
}

// Frame update: a history tilted by phi out of the tangent plane is projected onto it and
// rescaled to its old magnitude |h| (then the zero-velocity increment adds nothing).
TEST(StaticOverlap, HistoryFrameRotationKeepsMagnitude) {
  for (const TangentialCase& c : tangential_cases()) {
    const double s = 0.1 * c.normal_force() / c.spring();
    const double phi = 0.2;
    double hx = s * (std::cos(phi) * c.tx() + std::sin(phi) * c.nx());
    double hy = s * (std::cos(phi) * c.ty() + std::sin(phi) * c.ny());
    const PairOutput f = evaluate(c.law(), c.at_rest(), hx, hy, /*update_history=*/true);
    EXPECT_NEAR((hx * c.tx() + hy * c.ty()) / s, 1.0, relative_tolerance);
    EXPECT_NEAR((hx * c.nx() + hy * c.ny()) / s, 0.0, relative_tolerance);
    EXPECT_NEAR((f.fx * c.tx() + f.fy * c.ty()) / (-c.spring() * s), 1.0, relative_tolerance);
  }
}

// Coulomb cap: a history beyond mu_p F_n / (k_t sqrt(xi)) gives |F_t| = mu_p F_n along -h, and
// the history is reset to the value that the capped force stretches: h = -F_t / (k_t sqrt(xi)).
TEST(StaticOverlap, CoulombCapAndHistoryReset) {
  for (const TangentialCase& c : tangential_cases()) {
    const double s = 3.0 * c.friction * c.normal_force() / c.spring();
    double hx = s * c.tx(), hy = s * c.ty();
    const PairOutput f = evaluate(c.law(), c.at_rest(), hx, hy, /*update_history=*/false);
    const double capped = c.friction * c.normal_force();
    EXPECT_NEAR((f.fx * c.tx() + f.fy * c.ty()) / -capped, 1.0, relative_tolerance);
    EXPECT_NEAR((hx * c.tx() + hy * c.ty()) / (capped / c.spring()), 1.0, relative_tolerance);
  }
}

// The pair loop adds the contact torque to both spheres with the same sign (a sliding pair
// spins both the same way): two touching spheres spinning at omega, frictional start.
TEST(StaticOverlap, TorqueReachesBothSpheresThroughSimulation) {
  Scene scene;
  const double d = scene.material.diameter;
  const double xi = 0.05 * d;
  const double r = d - xi;
  const double omega = 0.01;  // [rad/s], slip (d/2)(2 omega) = 1e-5 m/s, far below the cap
  Simulation simulation = two_sphere_simulation(scene, {50 * d - r / 2, 50 * d, 0, 0, omega},
                                                {50 * d + r / 2, 50 * d, 0, 0, omega});
  simulation.start_frozen(/*friction=*/0.5);
  const Particles& p = simulation.particles();
  // n = (r_0 - r_1)/r = -x, t = z x n = -y; slip of 0 relative to 1 along t:
  // v_t . t = -(d/2)(omega_0 + omega_1). The first evaluation (setup) has h = 0, so
  // F_t = -eta v_t and the torque on each is -(d/2 - xi/2)(n x F_t).z = -(d/2 - xi/2) F_t.t.
  const double distance = p.x[1] - p.x[0];
  const double overlap = d - distance;
  const double eta =
      tsuji_kappa(scene.restitution) *
      std::sqrt(pair_mass(scene.material) * normal_stiffness(scene.material) * std::sqrt(overlap));
  const double slip = -0.5 * d * 2.0 * omega;
  const double force_t = -eta * slip;
  const double expected_torque = -(0.5 * d - 0.5 * overlap) * force_t;
  EXPECT_NEAR(p.torque[0] / expected_torque, 1.0, relative_tolerance);
  EXPECT_EQ(p.torque[1], p.torque[0]);
  // F_t along t = -y on sphere 0.
  EXPECT_NEAR(p.fy[0] / -force_t, 1.0, relative_tolerance);
  EXPECT_EQ(p.fy[1], -p.fy[0]);
}

}  // namespace
}  // namespace orowan::kernel::test
