// The measured glide of the dislocation against Orowan's relation (reduce/dislocation_glide.hpp)
// on real sheared crystals.
//
// Reference: the exact kinematics of the bicrystal (derived in dislocation_glide.hpp): with one
// dislocation carrying all the slip at a steady elastic strain, the core glides at
// v_d = L H shear_rate / b relative to the upper half. Tolerance: 3% and 3 errors, as the
// issue of a real sheared crystal allows for the elastic strain's fluctuations over a short
// window. Where the crystal breaks down (the fastest demo rates) the count exceeds 1 or the
// ratio leaves 1.

#include "reduce/dislocation_glide.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stats/steady_value.hpp"
#include "tests/reduce/sheared_crystal.hpp"

namespace orowan::reduce::test {
namespace {

DislocationGlide glide_of(const ShearedCrystal& crystal) {
  const std::size_t begin = stats::steady_window_begin(crystal.series.sigma_yy().size(), 0.5);
  const DislocationGlide g = measure_glide(crystal.run, crystal.series, begin);
  std::printf("v_d %.4g m/s measured %.4g +- %.2g ratio %.4f +- %.4f count %g passes %.1f 1-d %d\n",
              crystal.run.dislocation_speed, g.v_d_measured, g.v_d_measured_error,
              g.v_d_measured_over_orowan, g.v_d_measured_over_orowan_error, g.dislocations,
              g.passes, g.measured_single_dislocation);
  return g;
}

kernel::Scene demo_scene(int cells_x, double alpha) {
  kernel::Scene scene;
  scene.shape = {cells_x, 20, alpha};
  return scene;
}

TEST(DislocationGlide, SingleDislocationGlidesAtTheOrowanVelocity) {
  for (const int cells_x : {50, 100}) {
    const ShearedCrystal crystal =
        shear_crystal(demo_scene(cells_x, 0.05), {1.0, 0.0}, 30000, 120000, 500);
    ASSERT_FALSE(crystal.failed);
    const DislocationGlide g = glide_of(crystal);
    EXPECT_EQ(g.dislocations, 1.0);
    EXPECT_NEAR(g.v_d_measured_over_orowan, 1.0, 0.03);
    EXPECT_NEAR(g.v_d_measured_over_orowan, 1.0, 3.0 * g.v_d_measured_over_orowan_error + 1e-3);
    EXPECT_TRUE(g.measured_single_dislocation);
    // 120000 steps at rate 1: the core passes through the period ~ v_d t / L = N_y-ish times.
    EXPECT_GT(g.passes, 10.0);
  }
}

TEST(DislocationGlide, BreakdownAtTheFastestDemoRateIsSeen) {
  const ShearedCrystal crystal =
      shear_crystal(demo_scene(50, 0.03), {20.0, 0.0}, 30000, 40000, 200);
  ASSERT_FALSE(crystal.failed);
  const DislocationGlide g = glide_of(crystal);
  EXPECT_TRUE(g.dislocations > 1.0 || std::abs(g.v_d_measured_over_orowan - 1.0) > 0.03);
  EXPECT_FALSE(g.measured_single_dislocation);
}

}  // namespace
}  // namespace orowan::reduce::test
