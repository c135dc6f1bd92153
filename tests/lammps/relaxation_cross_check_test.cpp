// The relaxation protocol against LAMMPS: from the as-built bicrystal (overlaps far above
// alpha d where the two halves meet), 500 steps with the top wall rigid in x under the mean x
// force on its particles (LAMMPS: fix aveforce 0.0 NULL NULL + fix setforce NULL 0.0 0.0 +
// fix nve on the wall). Reference: LAMMPS on the same state; both do the same operations up to
// their order, so positions agree to rounding: tolerance 1e-9 d, as for the shear cross-check.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kernel/simulation.hpp"
#include "reference/lammps_run.hpp"

namespace orowan {
namespace {

TEST(RelaxationCrossCheck, TopWallUnderMeanForceAndCrystalMatchLammpsAfter500Steps) {
  if (!reference::find_lammps_executable()) {
    GTEST_SKIP() << "LAMMPS executable 'lmp' not on PATH (apt-get install lammps); "
                    "the LAMMPS cross-check is skipped";
  }
  constexpr long steps = 500;
  kernel::Simulation simulation{kernel::Scene{}};
  const kernel::Particles built = simulation.particles();
  simulation.start_relaxation();
  simulation.advance(steps, steps);  // the last step is a recording step
  ASSERT_FALSE(simulation.failure().has_value()) << simulation.failure()->reason;
  const kernel::Particles& k = simulation.particles();

  reference::LammpsJob job;
  job.scene = simulation.scene();
  job.particles = built;
  job.box = simulation.box();
  job.protocol = kernel::WallProtocol::relaxation;
  job.steps = steps;
  job.snapshot_steps = {steps};
  const reference::LammpsResult lammps = reference::run_lammps(job);
  const kernel::Particles& l = lammps.snapshots.at(0).particles;
  ASSERT_EQ(l.size(), k.size());

  const double length = simulation.box().length;
  const double tolerance = 1e-9 * simulation.scene().material.diameter;
  double largest_deviation = 0.0;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const double dx = k.x[i] - l.x[i];
    largest_deviation =
        std::max({largest_deviation, std::fabs(dx - length * std::round(dx / length)),
                  std::fabs(k.y[i] - l.y[i])});
  }
  RecordProperty("largest_position_deviation_d",
                 fmt::format("{:.3g}", largest_deviation / simulation.scene().material.diameter));
  EXPECT_LE(largest_deviation, tolerance);

  // The wall moved as one body in both codes, by the same amount, and did move.
  const std::size_t top = k.mobile_end;
  const double kernel_shift = k.x[top] - built.x[top];
  for (std::size_t i = top; i < k.size(); ++i) {
    const double dx = l.x[i] - built.x[i];
    EXPECT_NEAR(dx - length * std::round(dx / length), kernel_shift, tolerance)
        << "wall particle " << i;
    EXPECT_EQ(l.y[i], built.y[i]) << "wall particle " << i << " moved in y";
  }
  EXPECT_NE(kernel_shift, 0.0);
  EXPECT_NEAR(simulation.last_observables().wall_displacement, kernel_shift, tolerance);
}

}  // namespace
}  // namespace orowan
