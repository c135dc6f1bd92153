// Head-on collision of two free spheres at nominal e = 0.4: the restitution coefficient
// orowan gives equals the one LAMMPS gives (Debian `lmp`, 29 Sep 2021, pair granular
// hertz/material ... damping tsuji, whose damping has no sqrt(2) factor) to 1e-6.
// Both integrate the same force law with the same velocity-Verlet steps, so they agree to
// rounding; 1e-6 is the tolerance the specification sets for the LAMMPS cross-checks.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/simulation.hpp"
#include "reference/lammps_run.hpp"

namespace orowan {
namespace {

TEST(RestitutionCrossCheck, HeadOnCollisionAtNominalRestitution04MatchesLammps) {
  if (!reference::find_lammps_executable()) {
    GTEST_SKIP() << "LAMMPS executable 'lmp' not on PATH (apt-get install lammps); "
                    "the LAMMPS cross-check is skipped";
  }
  kernel::Scene scene;
  scene.restitution = 0.4;
  const double d = scene.material.diameter;
  constexpr double speed = 0.05;  // each sphere, towards the other [m/s]
  // Two mobile spheres and no walls, far from every boundary: a box of 20 d x 20 d.
  kernel::Box box{20.0 * d, 20.0 * d, d};
  kernel::Particles particles;
  particles.push_back(9.5 * d, 10.0 * d);
  particles.push_back(10.5 * d + 1e-3 * d, 10.0 * d);  // a gap of 1e-3 d before contact
  particles.vx = {speed, -speed};
  particles.mobile_begin = 0;
  particles.mobile_end = 2;
  // Contact time ~ 2.9 xi_max / v_rel ~ 3e-4 s ~ 35 steps; 200 steps see it start and end.
  constexpr long steps = 200;

  kernel::Simulation simulation(scene, particles, box);
  simulation.start_frozen();
  simulation.advance(steps);
  const kernel::Particles& k = simulation.particles();
  ASSERT_GT(k.x[1] - k.x[0], d) << "the spheres are still in contact";
  const double orowan_restitution = (k.vx[1] - k.vx[0]) / (2.0 * speed);

  reference::LammpsJob job;
  job.scene = scene;
  job.particles = particles;
  job.box = box;
  job.protocol = kernel::WallProtocol::frozen;
  job.steps = steps;
  job.snapshot_steps = {steps};
  const reference::LammpsResult lammps = reference::run_lammps(job);
  const kernel::Particles& l = lammps.snapshots.at(0).particles;
  ASSERT_GT(l.x[1] - l.x[0], d) << "the spheres are still in contact in LAMMPS";
  const double lammps_restitution = (l.vx[1] - l.vx[0]) / (2.0 * speed);

  RecordProperty("orowan_restitution", fmt::format("{:.12f}", orowan_restitution));
  RecordProperty("lammps_restitution", fmt::format("{:.12f}", lammps_restitution));
  EXPECT_NEAR(orowan_restitution, lammps_restitution, 1e-6);
  // Not vacuous: the collision happened and dissipated energy.
  EXPECT_GT(lammps_restitution, 0.0);
  EXPECT_LT(lammps_restitution, 1.0);
}

}  // namespace
}  // namespace orowan
