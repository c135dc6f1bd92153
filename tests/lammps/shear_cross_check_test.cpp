// Cross-check of the kernel against LAMMPS (Debian `lmp`, 29 Sep 2021) on the same state:
// the relaxed (100,40), alpha 0.05, e 0.4 crystal sheared at rate 1, with mu_p = 0.1 and 0.
//
// Reference: LAMMPS pair_style granular hertz/material ... damping tsuji tangential mindlin
// NULL 1.0 mu_p, fix nve/sphere, fix move for the top wall (reference/lammps_input_script.hpp).
// Both codes do the same floating-point operations up to their order, so they agree to
// rounding; the tolerances (those the specification sets for the LAMMPS cross-checks) leave
// room for rounding only:
//   forces after the first step    1e-10 k_n (alpha d)^{3/2} (the typical contact force);
//   torques after the first step   the same force scale times the lever arm d/2;
//   positions after 200 steps      1e-9 d (x compared modulo L: the codes wrap at other times);
//   stresses at steps 0..1000      1e-8 sigma_yy of the step; mobile contact count exactly.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kernel/material.hpp"
#include "reference/lammps_run.hpp"
#include "relaxed_crystal.hpp"

namespace orowan {
namespace {

constexpr double shear_rate = 1.0;

// Largest |a_i - b_i| and where it occurs.
struct Deviation {
  double value = 0.0;
  std::size_t index = 0;
};

template <class Difference>
Deviation largest_deviation(std::size_t count, Difference difference) {
  Deviation worst;
  for (std::size_t i = 0; i < count; ++i) {
    const double d = std::fabs(difference(i));
    if (!(d <= worst.value)) worst = {d, i};  // a NaN wins, so it is reported
  }
  return worst;
}

class ShearCrossCheck : public ::testing::TestWithParam<double> {
 protected:
  void SetUp() override {
    if (!reference::find_lammps_executable()) {
      GTEST_SKIP() << "LAMMPS executable 'lmp' not on PATH (apt-get install lammps); "
                      "the LAMMPS cross-check is skipped";
    }
  }

  double friction() const { return GetParam(); }

  // The relaxed crystal, started in shear at this test's mu_p.
  kernel::Simulation sheared_kernel() const {
    kernel::Simulation simulation = testing::relaxed_crystal();
    simulation.start_shear({shear_rate, friction()});
    return simulation;
  }

  reference::LammpsJob lammps_job(long steps) const {
    const kernel::Simulation& relaxed = testing::relaxed_crystal();
    reference::LammpsJob job;
    job.scene = relaxed.scene();
    job.particles = relaxed.particles();
    job.box = relaxed.box();
    job.protocol = kernel::WallProtocol::shear;
    job.shear_rate = shear_rate;
    job.friction = friction();
    job.steps = steps;
    return job;
  }

  // The typical contact force k_n (alpha d)^{3/2} [N].
  static double contact_force_scale() {
    const kernel::Scene& scene = testing::relaxed_crystal().scene();
    const double overlap = scene.shape.alpha * scene.material.diameter;
    return kernel::hertz_stiffness(scene.material) * overlap * std::sqrt(overlap);
  }
};

TEST_P(ShearCrossCheck, ForcesAndTorquesAfterTheFirstStepMatchLammps) {
  kernel::Simulation simulation = sheared_kernel();
  simulation.advance(1);
  const kernel::Particles& k = simulation.particles();

  reference::LammpsJob job = lammps_job(1);
  job.snapshot_steps = {1};
  const reference::LammpsResult lammps = reference::run_lammps(job);
  ASSERT_EQ(lammps.snapshots.size(), 1u);
  ASSERT_EQ(lammps.snapshots[0].step, 1);
  const kernel::Particles& l = lammps.snapshots[0].particles;
  ASSERT_EQ(l.size(), k.size());

  const double force_tolerance = 1e-10 * contact_force_scale();
  const double torque_tolerance = force_tolerance * 0.5 * simulation.scene().material.diameter;
  const Deviation fx =
      largest_deviation(k.size(), [&](std::size_t i) { return k.fx[i] - l.fx[i]; });
  const Deviation fy =
      largest_deviation(k.size(), [&](std::size_t i) { return k.fy[i] - l.fy[i]; });
  const Deviation torque =
      largest_deviation(k.size(), [&](std::size_t i) { return k.torque[i] - l.torque[i]; });
  RecordProperty("largest_force_deviation_N", fmt::format("{:.3g}", std::max(fx.value, fy.value)));
  RecordProperty("largest_torque_deviation_Nm", fmt::format("{:.3g}", torque.value));
  EXPECT_LE(fx.value, force_tolerance) << "fx of particle " << fx.index;
  EXPECT_LE(fy.value, force_tolerance) << "fy of particle " << fy.index;
  EXPECT_LE(torque.value, torque_tolerance) << "torque of particle " << torque.index;

  // The comparison is not vacuous: the crystal is loaded, and friction makes torques.
  const Deviation largest_fy = largest_deviation(l.size(), [&](std::size_t i) { return l.fy[i]; });
  EXPECT_GT(largest_fy.value, contact_force_scale());
  const Deviation largest_torque =
      largest_deviation(l.size(), [&](std::size_t i) { return l.torque[i]; });
  if (friction() > 0.0) {
    EXPECT_GT(largest_torque.value, 1e3 * torque_tolerance);
  } else {
    EXPECT_EQ(largest_torque.value, 0.0) << "LAMMPS made torques with mu_p = 0";
  }
}

TEST_P(ShearCrossCheck, PositionsAfter200StepsMatchLammps) {
  constexpr long steps = 200;
  kernel::Simulation simulation = sheared_kernel();
  simulation.advance(steps);
  const kernel::Particles& k = simulation.particles();

  reference::LammpsJob job = lammps_job(steps);
  job.snapshot_steps = {steps};
  const reference::LammpsResult lammps = reference::run_lammps(job);
  ASSERT_EQ(lammps.snapshots.size(), 1u);
  ASSERT_EQ(lammps.snapshots[0].step, steps);
  const kernel::Particles& l = lammps.snapshots[0].particles;
  ASSERT_EQ(l.size(), k.size());

  const double length = simulation.box().length;
  const double tolerance = 1e-9 * simulation.scene().material.diameter;
  const Deviation x = largest_deviation(k.size(), [&](std::size_t i) {
    const double dx = k.x[i] - l.x[i];
    return dx - length * std::round(dx / length);
  });
  const Deviation y = largest_deviation(k.size(), [&](std::size_t i) { return k.y[i] - l.y[i]; });
  RecordProperty(
      "largest_position_deviation_d",
      fmt::format("{:.3g}", std::max(x.value, y.value) / simulation.scene().material.diameter));
  EXPECT_LE(x.value, tolerance) << "x (mod L) of particle " << x.index;
  EXPECT_LE(y.value, tolerance) << "y of particle " << y.index;

  // The particles did move: the sheared top wall alone travels v_w t = shear_rate H t.
  const kernel::Particles& start = testing::relaxed_crystal().particles();
  const Deviation travel = largest_deviation(k.size(), [&](std::size_t i) {
    const double dx = l.x[i] - start.x[i];
    return dx - length * std::round(dx / length);
  });
  EXPECT_GT(travel.value,
            0.5 * shear_rate * simulation.box().height * steps * simulation.scene().time_step);
}

TEST_P(ShearCrossCheck, StressAndContactsAtEachOfTheFirst1000StepsMatchLammps) {
  constexpr long steps = 1000;
  kernel::Simulation simulation = sheared_kernel();
  std::vector<kernel::Observables> kernel_records = {simulation.last_observables()};
  simulation.advance(steps, 1, [&](const kernel::Observables& o) { kernel_records.push_back(o); });
  ASSERT_FALSE(simulation.failure().has_value()) << simulation.failure()->reason;

  reference::LammpsJob job = lammps_job(steps);
  job.observable_interval = 1;
  const reference::LammpsResult lammps = reference::run_lammps(job);
  ASSERT_EQ(lammps.observables.size(), kernel_records.size());

  const double mobile = static_cast<double>(simulation.particles().mobile_count());
  int reported = 0;
  double largest_relative_deviation = 0.0;  // |sigma_orowan - sigma_LAMMPS| / sigma_yy
  for (std::size_t s = 0; s < kernel_records.size(); ++s) {
    const kernel::Observables& k = kernel_records[s];
    const reference::LammpsObservables& l = lammps.observables[s];
    ASSERT_EQ(k.step, l.step);
    const double tolerance = 1e-8 * std::fabs(l.sigma_yy);
    const double contacts = 6.0 * mobile - k.coordination_deficit;
    const bool agree = std::fabs(k.sigma_xx - l.sigma_xx) <= tolerance &&
                       std::fabs(k.sigma_yy - l.sigma_yy) <= tolerance &&
                       std::fabs(k.sigma_xy - l.sigma_xy) <= tolerance &&
                       contacts == static_cast<double>(l.mobile_contacts);
    for (const double deviation :
         {k.sigma_xx - l.sigma_xx, k.sigma_yy - l.sigma_yy, k.sigma_xy - l.sigma_xy}) {
      largest_relative_deviation =
          std::max(largest_relative_deviation, std::fabs(deviation) / std::fabs(l.sigma_yy));
    }
    if (!agree && reported++ < 5) {
      ADD_FAILURE() << fmt::format(
          "step {}: orowan sigma_xx {:.12g} sigma_yy {:.12g} sigma_xy {:.12g} contacts {}; "
          "LAMMPS {:.12g} {:.12g} {:.12g} {} (tolerance {:.3g} Pa)",
          k.step, k.sigma_xx, k.sigma_yy, k.sigma_xy, contacts, l.sigma_xx, l.sigma_yy, l.sigma_xy,
          l.mobile_contacts, tolerance);
    }
  }
  RecordProperty("largest_stress_deviation_over_sigma_yy",
                 fmt::format("{:.3g}", largest_relative_deviation));
  EXPECT_EQ(reported, 0) << "steps whose observables disagree";

  // Not vacuous: the crystal is confined (sigma_yy > 0, compressive) and the shear loads it.
  EXPECT_GT(lammps.observables.back().sigma_yy, 0.0);
  EXPECT_NE(lammps.observables.back().sigma_xy, lammps.observables.front().sigma_xy);
}

INSTANTIATE_TEST_SUITE_P(FrictionCoefficients, ShearCrossCheck, ::testing::Values(0.1, 0.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return info.param > 0.0 ? std::string("mu_p_0_1")
                                                   : std::string("frictionless");
                         });

}  // namespace
}  // namespace orowan
