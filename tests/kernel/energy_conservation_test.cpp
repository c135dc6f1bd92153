// Energy conservation of the undamped, frictionless kernel: a perturbed triangular crystal
// (triangular_lattice.hpp, N_x = 20, N_y = 8, alpha = 0.05) between frozen walls, Tsuji
// damping switched off (Simulation::disable_damping: kappa(e) never vanishes for e in (0, 1],
// kappa(1) = 3e-4) and mu_p = 0. Frozen walls do no work, so the kinetic energy of the mobile
// particles plus the elastic energy (2/5) k_n xi^{5/2} of all contacts (walls included) is a
// constant of the motion.
//
// Reference: conservation of E = K + U. Tolerances:
//  - |E(t) - E(0)| <= 1e-6 E(0) over 1e5 steps (required). Velocity Verlet conserves a shadow
//    energy; the measured E fluctuates by ~1% of the perturbation energy K(0) at dt = 8.9e-6 s
//    (omega_max dt ~ 0.36 for the stiffest lattice mode). The perturbation (random velocities up
//    to 5e-3 m/s, displacements ~2e-7 m << the overlap alpha d = 5e-5 m, so no contact opens and
//    the potential stays smooth) is K(0) = 1.5e-5 E(0), so the fluctuation is ~1.5e-7 E(0).
//  - Because E(0) is dominated by the static compression, the first bound alone would miss a
//    force that is not -dU/dr by up to ~10%. So the error is also bounded relative to K(0),
//    |E(t) - E(0)| <= 2e-2 K(0), and it must be the O(dt^2) Verlet fluctuation: halving dt
//    divides it by 4 (accepted 3..5). A force inconsistent with U, or energy lost or gained at
//    the walls or at neighbour rebuilds, leaves an error that does not shrink with dt: scaling
//    the Hertz force (not the energy) by 1.003 fails this test, by 1.001 it does not (finer
//    consistency of F and U is checked in static_overlap_test.cpp, to 1e-12).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "kernel/simulation.hpp"
#include "triangular_lattice.hpp"

namespace orowan::kernel::test {
namespace {

constexpr double velocity_amplitude = 5e-3;  // [m/s]

struct EnergyRecord {
  double initial_total = 0.0;     // E(0) [J]
  double initial_kinetic = 0.0;   // K(0) [J]
  double max_deviation = 0.0;     // max |E(t) - E(0)| [J]
  double min_coordination = 6.0;  // smallest Z seen
  double max_coordination = 6.0;
  long recorded_steps = 0;
};

EnergyRecord run_perturbed_crystal(double time_step, long steps) {
  Scene scene;
  scene.restitution = 1.0;
  scene.time_step = time_step;
  const double d = scene.material.diameter;
  Lattice lattice = triangular_lattice(20, 8, (1.0 - 0.05) * d, d);
  Particles& p = lattice.particles;
  // Uniform velocities in [-a, a] per component from a portable generator.
  std::mt19937_64 generator(20261214);
  const auto uniform = [&] {
    return velocity_amplitude * (2.0 * static_cast<double>(generator() >> 11) * 0x1.0p-53 - 1.0);
  };
  for (std::size_t i = p.mobile_begin; i < p.mobile_end; ++i) {
    p.vx[i] = uniform();
    p.vy[i] = uniform();
  }
  Simulation simulation(scene, std::move(p), lattice.box);
  simulation.disable_damping(true);
  simulation.start_frozen(/*friction=*/0.0);
  EnergyRecord record;
  const Observables& start = simulation.last_observables();
  record.initial_total = start.kinetic_energy + start.elastic_energy;
  record.initial_kinetic = start.kinetic_energy;
  simulation.advance(steps, 100, [&](const Observables& o) {
    const double total = o.kinetic_energy + o.elastic_energy;
    record.max_deviation = std::max(record.max_deviation, std::fabs(total - record.initial_total));
    record.min_coordination = std::min(record.min_coordination, o.coordination);
    record.max_coordination = std::max(record.max_coordination, o.coordination);
    ++record.recorded_steps;
  });
  EXPECT_FALSE(simulation.failure().has_value());
  return record;
}

TEST(EnergyConservation, PerturbedCrystalConservesEnergy) {
  const double time_step = Scene{}.time_step;
  const EnergyRecord coarse = run_perturbed_crystal(time_step, 100000);
  ASSERT_EQ(coarse.recorded_steps, 1000);
  // The contact network never changes (every mobile particle keeps its six contacts).
  EXPECT_EQ(coarse.min_coordination, 6.0);
  EXPECT_EQ(coarse.max_coordination, 6.0);
  EXPECT_LE(coarse.max_deviation, 1e-6 * coarse.initial_total);
  EXPECT_LE(coarse.max_deviation, 2e-2 * coarse.initial_kinetic);

  // Same physical time at dt / 2: the Verlet fluctuation is O(dt^2).
  const EnergyRecord fine = run_perturbed_crystal(time_step / 2, 200000);
  EXPECT_EQ(fine.initial_total, coarse.initial_total);
  const double ratio = coarse.max_deviation / fine.max_deviation;
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
}

}  // namespace
}  // namespace orowan::kernel::test
