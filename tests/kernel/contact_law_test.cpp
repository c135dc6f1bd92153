// The checks every contact law passes (kernel/contact_law.hpp), run over each law by GoogleTest's
// typed tests: a new law is added to `ContactLaws` below and gets them all.
//
//   - Newton's third law: the pair seen from j (r_j - r_i, v_j - v_i, history -h) gets the
//     opposite force and the same torque. Exact: the law's arithmetic is odd in the relative
//     vectors and IEEE rounding is symmetric under negation. Through the pair loop too.
//   - No overlap, no force: at r >= d force, torque, overlap, history and energy are 0.
//   - Static overlap: the force is the Hertz law k_n xi^{3/2} along n (closed_forms.hpp),
//     relative tolerance 1e-12 (the rounding of a few operations, amplified by d/xi <= 1e3
//     where xi = d - r is formed; as static_overlap_test.cpp).
//   - F = -dU/dr: the central difference (U(r + h) - U(r - h)) / (2h) of the law's elastic energy
//     against its elastic force, h = 1e-3 xi. Tolerance 1e-6 relative: the truncation error of
//     the central difference is U''' h^2 / 6 = (h/xi)^2 / 8 = 1.25e-7 of U' = k_n xi^{3/2}
//     (U''' = (3/4) k_n xi^{-1/2}); rounding adds ~eps d / h <= 2e-10 (eps of r ~ d, divided by
//     2h); measured 1.25e-7 at every overlap. A force inconsistent with U by more than 1e-6
//     fails.
//   - The elastic energy a recording step sums is the law's: a law whose elastic_energy is
//     twice its base's records exactly twice the energy through the pair loop (the concept
//     ContactLaw makes elastic_energy part of a law), and the base's equals its evaluation's.
//   - A damped head-on collision loses energy: through the Simulation (pair loop and velocity
//     Verlet), E = K + U_n never exceeds its value at the step before by more than 1e-9 E(0)
//     (velocity Verlet's O(dt^2) energy fluctuation at dt = 8.9e-7 s, 1/10 of the default, is
//     far below the Tsuji loss per step: measured, E never rises), and after the spheres
//     separate E < 0.9 E(0) (measured 0.12 E(0) at nominal e = 0.2, 0.49 E(0) at e = 0.6).

#include "kernel/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "closed_forms.hpp"
#include "kernel/hertz_mindlin_tsuji.hpp"
#include "kernel/hertz_tsuji.hpp"
#include "kernel/pair_loop.hpp"
#include "two_spheres.hpp"

namespace orowan::kernel::test {
namespace {

constexpr double restitution = 0.4;
constexpr double friction = 0.3;
constexpr double time_step = 8.9e-6;  // [s]

template <class Law>
Law make_law(const Material& material = Material{}, double e = restitution) {
  return Law{make_contact_constants(material, e, friction, time_step)};
}

// A Simulation of two spheres that uses `Law`: the frictional law at mu_p > 0.
template <class Law>
void start_with_law(Simulation& simulation) {
  simulation.start_frozen(Law::needs_history ? friction : 0.0);
  ASSERT_EQ(simulation.contact_law(),
            Law::needs_history ? ContactLawKind::hertz_mindlin_tsuji : ContactLawKind::hertz_tsuji);
}

// Sphere i at the origin side of j: r_i - r_j = r (cos a, sin a), moving and spinning, with a
// history along the tangent (laws without history ignore it).
PairInput moving_pair(double distance, double angle) {
  PairInput in;
  in.dx = distance * std::cos(angle);
  in.dy = distance * std::sin(angle);
  in.dvx = -0.03;
  in.dvy = 0.011;
  in.spin_sum = 2.5;
  in.history_x = -1e-7 * std::sin(angle);
  in.history_y = 1e-7 * std::cos(angle);
  return in;
}

PairInput reversed(const PairInput& in) {
  PairInput out = in;
  out.dx = -in.dx;
  out.dy = -in.dy;
  out.dvx = -in.dvx;
  out.dvy = -in.dvy;
  out.history_x = -in.history_x;
  out.history_y = -in.history_y;
  return out;
}

template <class Law>
class ContactLawTest : public ::testing::Test {};

using ContactLaws = ::testing::Types<HertzTsuji, HertzMindlinTsuji>;
TYPED_TEST_SUITE(ContactLawTest, ContactLaws);

TYPED_TEST(ContactLawTest, NewtonsThirdLaw) {
  const TypeParam law = make_law<TypeParam>();
  const double d = Material{}.diameter;
  for (const double overlap_fraction : {1e-3, 0.02, 0.1}) {
    for (const double angle : {0.0, 0.4, 2.2, -1.3}) {
      const PairInput ij = moving_pair((1.0 - overlap_fraction) * d, angle);
      for (const bool update_history : {false, true}) {
        const PairOutput on_i = law.evaluate(ij, update_history);
        const PairOutput on_j = law.evaluate(reversed(ij), update_history);
        EXPECT_NE(on_i.fx, 0.0);
        EXPECT_EQ(on_j.fx, -on_i.fx);
        EXPECT_EQ(on_j.fy, -on_i.fy);
        EXPECT_EQ(on_j.torque, on_i.torque);
        EXPECT_EQ(on_j.history_x, -on_i.history_x);
        EXPECT_EQ(on_j.history_y, -on_i.history_y);
        EXPECT_EQ(on_j.overlap, on_i.overlap);
        EXPECT_EQ(on_j.elastic_energy, on_i.elastic_energy);
        if (!TypeParam::needs_rotation) {
          EXPECT_EQ(on_i.torque, 0.0);
        }
      }
    }
  }
}

// Through the generic pair loop: the two spheres of a touching, moving pair get opposite forces
// and the same torque.
TYPED_TEST(ContactLawTest, NewtonsThirdLawThroughPairLoop) {
  Scene scene;
  const double d = scene.material.diameter;
  const double r = 0.98 * d;
  Simulation simulation =
      two_sphere_simulation(scene, {50 * d, 50 * d, 0.02, -0.01, 3.0},
                            {50 * d + 0.6 * r, 50 * d + 0.8 * r, -0.01, 0, 1.0});
  start_with_law<TypeParam>(simulation);
  simulation.advance(3);
  const Particles& p = simulation.particles();
  EXPECT_NE(p.fx[0], 0.0);
  EXPECT_EQ(p.fx[1], -p.fx[0]);
  EXPECT_EQ(p.fy[1], -p.fy[0]);
  EXPECT_EQ(p.torque[1], p.torque[0]);
  if (TypeParam::needs_rotation) {
    EXPECT_NE(p.torque[0], 0.0);
  }
}

// A law like `Base` whose elastic energy is twice Base's.
template <class Base>
struct DoubledEnergy : Base {
  double elastic_energy(double overlap) const { return 2.0 * Base::elastic_energy(overlap); }
};

// The elastic energy the pair loop sums on a recording step, with `law`, for the pairs of
// `simulation` (its list and particles).
template <class Law>
double recorded_elastic_energy(const Law& law, const Simulation& simulation) {
  static_assert(ContactLaw<Law>);
  const NeighborList& list = simulation.neighbor_list();
  Particles particles = simulation.particles();
  TangentialHistory history;
  if constexpr (Law::needs_history) history.resize_for(list);
  PairScratch scratch;
  size_pair_buffers(pair_loop_shape<Law>(/*record=*/true, /*energy=*/false), list, particles.size(),
                    scratch, nullptr);
  PairSums sums;
  compute_pair_forces(law, list, particles, history, /*update_history=*/false, scratch,
                      PairLoopOutputs{.sums = &sums});
  return sums.elastic_energy;
}

TYPED_TEST(ContactLawTest, RecordedElasticEnergyIsTheLaws) {
  Scene scene;
  const double d = scene.material.diameter;
  const double r = 0.97 * d;
  Simulation simulation = two_sphere_simulation(scene, {50 * d, 50 * d, 0.0, 0.0, 0.0},
                                                {50 * d + 0.6 * r, 50 * d + 0.8 * r, 0, 0, 0});
  start_with_law<TypeParam>(simulation);
  ASSERT_EQ(simulation.neighbor_list().size(), 1u);
  const TypeParam law = make_law<TypeParam>(scene.material);
  PairInput pair;
  pair.dx = -0.6 * r;
  pair.dy = -0.8 * r;
  const double evaluated = law.evaluate(pair, /*update_history=*/false).elastic_energy;
  const double recorded = recorded_elastic_energy(law, simulation);
  EXPECT_GT(recorded, 0.0);
  EXPECT_NEAR(recorded, evaluated, 1e-12 * evaluated);
  EXPECT_EQ(recorded_elastic_energy(DoubledEnergy<TypeParam>{law}, simulation), 2.0 * recorded);
}

TYPED_TEST(ContactLawTest, NoForceWithoutOverlap) {
  const TypeParam law = make_law<TypeParam>();
  const double d = Material{}.diameter;
  for (const double gap_fraction : {1e-9, 0.01, 0.3}) {
    for (const double angle : {0.0, 1.1, 3.0}) {
      for (const bool update_history : {false, true}) {
        const PairOutput out =
            law.evaluate(moving_pair((1.0 + gap_fraction) * d, angle), update_history);
        EXPECT_EQ(out.fx, 0.0) << gap_fraction << " " << angle;
        EXPECT_EQ(out.fy, 0.0);
        EXPECT_EQ(out.torque, 0.0);
        EXPECT_EQ(out.overlap, 0.0);
        EXPECT_EQ(out.history_x, 0.0);  // a separated pair forgets its history
        EXPECT_EQ(out.history_y, 0.0);
        EXPECT_EQ(out.elastic_energy, 0.0);
      }
    }
  }
}

TYPED_TEST(ContactLawTest, StaticOverlapGivesHertzForce) {
  const Material material;
  const TypeParam law = make_law<TypeParam>(material);
  const double d = material.diameter;
  const double k_n = normal_stiffness(material);
  for (const double overlap_fraction : {1e-3, 1e-2, 0.05, 0.2}) {
    for (const double angle : {0.0, 0.3, 2.5}) {
      PairInput at_rest;
      at_rest.dx = (1.0 - overlap_fraction) * d * std::cos(angle);
      at_rest.dy = (1.0 - overlap_fraction) * d * std::sin(angle);
      const double r = std::hypot(at_rest.dx, at_rest.dy);
      const double xi = d - r;  // from the stored components (their rounding defines xi)
      const double expected = k_n * xi * std::sqrt(xi);
      const PairOutput out = law.evaluate(at_rest, /*update_history=*/true);
      EXPECT_NEAR(out.fx * at_rest.dx / r + out.fy * at_rest.dy / r, expected, 1e-12 * expected)
          << overlap_fraction << " " << angle;
      EXPECT_NEAR(out.fx * at_rest.dy / r - out.fy * at_rest.dx / r, 0.0, 1e-12 * expected);
      EXPECT_NEAR(out.elastic_force, expected, 1e-12 * expected);
      EXPECT_EQ(out.damping_force, 0.0);
      EXPECT_EQ(out.torque, 0.0);
    }
  }
}

TYPED_TEST(ContactLawTest, ElasticForceIsMinusEnergyGradient) {
  const TypeParam law = make_law<TypeParam>();
  const double d = Material{}.diameter;
  const auto energy_at = [&](double distance, double angle) {
    PairInput at_rest;
    at_rest.dx = distance * std::cos(angle);
    at_rest.dy = distance * std::sin(angle);
    return law.evaluate(at_rest, /*update_history=*/true).elastic_energy;
  };
  for (const double overlap_fraction : {1e-3, 1e-2, 0.05, 0.2}) {
    for (const double angle : {0.0, 0.9}) {
      const double xi = overlap_fraction * d;
      const double r = d - xi;
      const double h = 1e-3 * xi;
      const double minus_gradient = -(energy_at(r + h, angle) - energy_at(r - h, angle)) / (2 * h);
      PairInput at_rest;
      at_rest.dx = r * std::cos(angle);
      at_rest.dy = r * std::sin(angle);
      const PairOutput out = law.evaluate(at_rest, /*update_history=*/true);
      const double normal_force = out.fx * std::cos(angle) + out.fy * std::sin(angle);
      EXPECT_NEAR(minus_gradient / normal_force, 1.0, 1e-6) << overlap_fraction << " " << angle;
    }
  }
}

TYPED_TEST(ContactLawTest, DampedHeadOnCollisionLosesEnergy) {
  for (const double e : {0.2, 0.6}) {
    Scene scene;
    scene.restitution = e;
    scene.time_step = time_step / 10;
    const double d = scene.material.diameter;
    const double v = 0.05;  // approach speed [m/s]
    Simulation simulation = two_sphere_simulation(scene, {50 * d - 0.51 * d, 50 * d, v / 2, 0, 0},
                                                  {50 * d + 0.51 * d, 50 * d, -v / 2, 0, 0});
    start_with_law<TypeParam>(simulation);
    const double initial = simulation.last_observables().kinetic_energy;
    double previous = initial, largest_rise = 0.0;
    bool touched = false, separated = false;
    for (long step = 0; step < 100000 && !separated; ++step) {
      simulation.advance(1, 1, [&](const Observables& o) {
        const double energy = o.kinetic_energy + o.elastic_energy;
        largest_rise = std::max(largest_rise, energy - previous);
        previous = energy;
        touched = touched || o.max_overlap > 0.0;
        separated = touched && o.max_overlap == 0.0;
      });
    }
    ASSERT_TRUE(separated) << "e " << e;
    EXPECT_LE(largest_rise, 1e-9 * initial) << "e " << e;
    EXPECT_LT(previous, 0.9 * initial) << "e " << e;
  }
}

}  // namespace
}  // namespace orowan::kernel::test
