// The frictionless fast path (HertzTsuji: no history, torques or spins) against the general
// Hertz-Mindlin-Tsuji law at mu_p = 0 (Simulation::force_general_contact_law), over 3000 shear
// steps at shear rate 1 of a small relaxed bicrystal (small_relaxed_crystal.hpp), including
// several neighbour-list rebuilds.
//
// Reference: at mu_p = 0 the Coulomb cap is 0, so the general law's tangential force, torques
// and spins are exactly zero and both laws give the same normal force from the same code
// (hertz_tsuji_normal). The trajectories may differ only by the rounding of a reordered or
// differently vectorised sum. Tolerance: positions to 1e-12 d, stresses to 1e-10 of sigma_yy.
// Justification (measured in the test itself): nudging one coordinate by one ulp changes the
// positions after 3000 steps by ~1e-14 d in this damped crystal (no chaotic growth), so
// rounding-level differences stay far below 1e-12 d, while any real difference of the laws
// (a force term, a spin) would not. Today the two paths agree bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kernel/simulation.hpp"
#include "small_relaxed_crystal.hpp"

namespace orowan::kernel::test {
namespace {

constexpr long shear_steps = 3000;
constexpr long record_interval = 100;

TEST(FastPath, FrictionlessGeneralLawGivesTheSameTrajectory) {
  const Simulation relaxed = small_relaxed_crystal();
  const double d = relaxed.scene().material.diameter;
  Simulation fast = relaxed;
  Simulation general = relaxed;
  Simulation nudged = relaxed;
  general.force_general_contact_law(true);
  const ShearSettings shear{/*shear_rate=*/1.0, /*friction=*/0.0};
  fast.start_shear(shear);
  general.start_shear(shear);
  EXPECT_EQ(fast.contact_law(), ContactLawKind::hertz_tsuji);
  EXPECT_EQ(general.contact_law(), ContactLawKind::hertz_mindlin_tsuji);

  std::vector<Observables> fast_records, general_records;
  fast.advance(shear_steps, record_interval,
               [&](const Observables& o) { fast_records.push_back(o); });
  general.advance(shear_steps, record_interval,
                  [&](const Observables& o) { general_records.push_back(o); });
  ASSERT_FALSE(fast.failure().has_value());
  ASSERT_FALSE(general.failure().has_value());
  EXPECT_GT(fast.neighbor_builds(), relaxed.neighbor_builds() + 1);  // rebuilds were crossed
  EXPECT_EQ(fast.neighbor_builds(), general.neighbor_builds());

  EXPECT_LE(max_position_difference(fast.particles(), general.particles()), 1e-12 * d);
  for (std::size_t i = 0; i < general.particles().size(); ++i) {
    EXPECT_EQ(general.particles().omega[i], 0.0) << "particle " << i;
  }
  ASSERT_EQ(fast_records.size(), general_records.size());
  ASSERT_EQ(fast_records.size(), static_cast<std::size_t>(shear_steps / record_interval));
  for (std::size_t r = 0; r < fast_records.size(); ++r) {
    const Observables& a = fast_records[r];
    const Observables& b = general_records[r];
    const double scale = a.sigma_yy;
    EXPECT_NEAR(a.sigma_xx, b.sigma_xx, 1e-10 * scale) << "record " << r;
    EXPECT_NEAR(a.sigma_yy, b.sigma_yy, 1e-10 * scale);
    EXPECT_NEAR(a.sigma_xy, b.sigma_xy, 1e-10 * scale);
    EXPECT_NEAR(a.sigma_yx, b.sigma_yx, 1e-10 * scale);
    EXPECT_EQ(a.coordination_deficit, b.coordination_deficit);
  }

  // The tolerance is meaningful: a one-ulp nudge stays at rounding level.
  Checkpoint state = nudged.checkpoint();
  const Particles& p = nudged.particles();
  double& x = state.reals.at("x")[p.mobile_begin + p.mobile_count() / 2];
  x = std::nextafter(x, 1.0);
  nudged.restore(state);
  nudged.start_shear(shear);
  nudged.advance(shear_steps);
  const double nudge_effect = max_position_difference(fast.particles(), nudged.particles());
  EXPECT_GT(nudge_effect, 0.0);
  EXPECT_LT(nudge_effect, 1e-13 * d);
}

}  // namespace
}  // namespace orowan::kernel::test
