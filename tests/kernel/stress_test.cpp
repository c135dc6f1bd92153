// Stress of static, uniformly compressed triangular crystals (triangular_lattice.hpp) against
// the closed form, and the sign convention of observables.hpp.
//
// Closed form: every mobile particle touches six neighbours (walls included) at distance b,
// along the directions theta = 0, 60, ..., 300 degrees, each pushing with F = k_n (d - b)^{3/2}.
// With S^(i)_ab = -1/2 sum_j r_ij,a F_ij,b and r_ij F_ij = b F e e (e the bond direction),
//   sigma_ab = -(1/V) sum_i S^(i)_ab = (N / 2V) b F sum_bonds e_a e_b,
// and sum over the six bonds of e_x e_x = e_y e_y = 3, e_x e_y = 0. With N = N_x N_y and
// V = L H d = N_x b * sqrt(3) (N_y + 1) b / 2 * d:
//   sigma_xx = sigma_yy = sqrt(3) N_y F / ((N_y + 1) b d),   sigma_xy = sigma_yx = 0.
// Compression is positive. Tolerance 1e-12 relative (sums of ~1e3 equal terms; the positions
// round at 1e-16 d, the overlaps d - b >= 0.01 d at ~1e-14); sigma_xy to 1e-12 sigma_yy.
//
// Shear sign: the same crystal with every particle (walls included) displaced affinely,
// x -> x + gamma y (the top wall moved forward, +x, for gamma > 0). Each of the six bond classes
// k becomes r_k = b (cos theta_k + gamma sin theta_k, sin theta_k) with force F(|r_k|) along it:
//   sigma_ab = (N / 2V) sum_k k_n (d - |r_k|)^{3/2} r_k,a r_k,b / |r_k|.
// Bonds leaning forward (60 deg) stretch, those leaning back (120 deg) compress, so
// sigma_xy < 0 for gamma > 0: in this compression-positive convention (minus the Cauchy
// stress) a crystal sheared forward has a negative sigma_xy. Tolerance 1e-9 relative to
// sigma_yy (the shear stress is a difference of nearly equal bond terms).
//
// Kinetic part: particles that touch nothing, moving with velocities v_i, give
// sigma_ab = (1/V) sum_i m v_a v_b (raw velocities), exactly, to 1e-14.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "closed_forms.hpp"
#include "kernel/simulation.hpp"
#include "triangular_lattice.hpp"

namespace orowan::kernel::test {
namespace {

TEST(Stress, CompressedLatticeMatchesClosedForm) {
  const Scene scene;
  const double d = scene.material.diameter;
  for (const double alpha : {0.01, 0.05, 0.09}) {
    for (const auto& [columns, rows] : {std::pair{20, 8}, std::pair{30, 12}, std::pair{101, 40}}) {
      const double b = (1.0 - alpha) * d;
      Lattice lattice = triangular_lattice(columns, rows, b, d);
      const Box box = lattice.box;
      Simulation simulation(scene, std::move(lattice.particles), box);
      simulation.start_frozen();
      const Observables& o = simulation.last_observables();
      const double overlap = d - b;
      const double force = normal_stiffness(scene.material) * overlap * std::sqrt(overlap);
      const double expected = std::sqrt(3.0) * rows * force / ((rows + 1) * b * d);
      SCOPED_TRACE(testing::Message() << columns << "x" << rows << " alpha " << alpha);
      EXPECT_GT(o.sigma_yy, 0.0);  // compression is positive
      EXPECT_NEAR(o.sigma_yy / expected, 1.0, 1e-12);
      EXPECT_NEAR(o.sigma_xx / expected, 1.0, 1e-12);
      EXPECT_NEAR(o.sigma_xy / expected, 0.0, 1e-12);
      EXPECT_NEAR(o.sigma_yx / expected, 0.0, 1e-12);
      // Six contacts per mobile particle: Z = 6 and no deficit.
      EXPECT_EQ(o.coordination, 6.0);
      EXPECT_EQ(o.coordination_deficit, 0.0);
      EXPECT_EQ(o.kinetic_energy, 0.0);
      // The top wall is pushed up by the mobile row below it: N_x particles, two bonds each
      // at 60 and 120 degrees, vertical component F sqrt(3)/2 each.
      EXPECT_NEAR(o.wall_force_y / (columns * std::sqrt(3.0) * force), 1.0, 1e-12);
      EXPECT_NEAR(o.wall_force_x / (columns * force), 0.0, 1e-12);
    }
  }
}

TEST(Stress, AffinelyShearedLatticeMatchesClosedFormAndSign) {
  const Scene scene;
  const double d = scene.material.diameter;
  const double alpha = 0.05;
  const double b = (1.0 - alpha) * d;
  const int columns = 30, rows = 12;
  for (const double gamma : {1e-3, -1e-3, 1e-2}) {
    Lattice lattice = triangular_lattice(columns, rows, b, d);
    Particles& p = lattice.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double x = p.x[i] + gamma * p.y[i];
      p.x[i] = x - lattice.box.length * std::floor(x / lattice.box.length);
    }
    const Box box = lattice.box;
    Simulation simulation(scene, std::move(p), box);
    simulation.start_frozen();
    const Observables& o = simulation.last_observables();

    double sum_xx = 0.0, sum_yy = 0.0, sum_xy = 0.0;
    for (int k = 0; k < 6; ++k) {
      const double theta = k * std::numbers::pi / 3.0;
      const double rx = b * (std::cos(theta) + gamma * std::sin(theta));
      const double ry = b * std::sin(theta);
      const double r = std::hypot(rx, ry);
      const double overlap = d - r;
      const double force = normal_stiffness(scene.material) * overlap * std::sqrt(overlap);
      sum_xx += force * rx * rx / r;
      sum_yy += force * ry * ry / r;
      sum_xy += force * rx * ry / r;
    }
    const double scale = columns * rows / (2.0 * box.volume());
    SCOPED_TRACE(testing::Message() << "gamma " << gamma);
    EXPECT_NEAR(o.sigma_yy / (scale * sum_yy), 1.0, 1e-9);
    EXPECT_NEAR(o.sigma_xx / (scale * sum_xx), 1.0, 1e-9);
    EXPECT_NEAR((o.sigma_xy - scale * sum_xy) / o.sigma_yy, 0.0, 1e-9);
    EXPECT_NEAR((o.sigma_yx - scale * sum_xy) / o.sigma_yy, 0.0, 1e-9);
    EXPECT_LT(o.sigma_xy * gamma, 0.0);                   // forward shear: negative sigma_xy
    EXPECT_GT(std::fabs(o.sigma_xy), 1e-3 * o.sigma_yy);  // the shear term is resolved
  }
}

TEST(Stress, KineticPartUsesRawVelocities) {
  Scene scene;
  const double d = scene.material.diameter;
  // A sparse lattice (spacing 2 d: nothing touches) of 10 x 4 mobile particles, walls at rest.
  Lattice lattice = triangular_lattice(10, 4, 2.0 * d, d);
  Particles& p = lattice.particles;
  const double m = sphere_mass(scene.material);
  double sum_xx = 0.0, sum_yy = 0.0, sum_xy = 0.0;
  for (std::size_t i = p.mobile_begin; i < p.mobile_end; ++i) {
    const double k = static_cast<double>(i);
    p.vx[i] = 1e-3 * (1.0 + 0.1 * k);  // a mean flow plus a spread: nothing is subtracted
    p.vy[i] = -2e-3 * (1.0 - 0.05 * k);
    sum_xx += m * p.vx[i] * p.vx[i];
    sum_yy += m * p.vy[i] * p.vy[i];
    sum_xy += m * p.vx[i] * p.vy[i];
  }
  const Box box = lattice.box;
  Simulation simulation(scene, std::move(p), box);
  simulation.start_frozen();
  const Observables& o = simulation.last_observables();
  const double volume = box.length * box.height * d;
  EXPECT_NEAR(o.sigma_xx / (sum_xx / volume), 1.0, 1e-14);
  EXPECT_NEAR(o.sigma_yy / (sum_yy / volume), 1.0, 1e-14);
  EXPECT_NEAR(o.sigma_xy / (sum_xy / volume), 1.0, 1e-14);
  EXPECT_NEAR(o.sigma_yx / (sum_xy / volume), 1.0, 1e-14);
  EXPECT_NEAR(o.kinetic_energy / (0.5 * (sum_xx + sum_yy)), 1.0, 1e-14);
  EXPECT_EQ(o.coordination, 0.0);
}

}  // namespace
}  // namespace orowan::kernel::test
