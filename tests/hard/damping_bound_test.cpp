// The spin bounds of both integrations of the tangential damping (kernel/stability.hpp) in a
// sheared crystal: the (50,20) bicrystal at alpha 0.09, e 0.2 (the lowest bounds of the study:
// 0.85 dt_0 explicit, 1.84 dt_0 exponential), mu_p 0.3, 1 /s, sheared 0.2 s from one relaxed
// state at 0.9 and 1.1 of each scheme's bound.
//
// Reference: the stress asymmetry of the reducer's validity measures (reduce/validity.hpp),
// |<sigma_xy - sigma_yx>| / |<sigma_xy>| over the second half of the run, the mean contact
// torque, which a steady state balances: below a bound it is balanced to rounding and noise,
// above it the stick contacts' spins ring at the time step and unbalance it. Measured (0.2 s
// of shear; the ringing grows on, the verdict's 1% threshold is reached in the audit's 1.78 s
// runs): explicit 1.5e-6 at 0.9, 5.5e-4 at 1.1; exponential 8.7e-7 at 0.9, 1.1e-3 at 1.1. The
// rotational share of the kinetic energy stays 0.03-0.05 in all four (the verdict's 0.25 is
// not reached this early). Tolerances: below 1e-5 at 0.9 and above 1e-4 at 1.1 of each bound.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "kernel/scene.hpp"
#include "kernel/simulation.hpp"
#include "kernel/stability.hpp"

namespace orowan::kernel {
namespace {

constexpr double study_time_step = 8.9e-6;  // dt_0 [s]

Scene crystal_scene() {
  Scene scene;
  scene.shape = BicrystalShape{50, 20, 0.09};
  scene.restitution = 0.2;
  scene.time_step = study_time_step;
  return scene;
}

struct SpinMeasures {
  double rotational_share = 0.0;     // sum E_rot / sum E_kin over the second half
  double asymmetry_over_mu_b = 0.0;  // |<sigma_xy - sigma_yx>| / <sigma_yy> / |mu_b|
};

SpinMeasures shear_at(const Simulation& relaxed, TangentialDamping scheme, double factor) {
  Scene scene = relaxed.scene();
  const double bound =
      max_stable_spin_time_step(scene.material, scene.shape.alpha, scene.restitution, scheme);
  scene.time_step = factor * bound;
  scene.tangential_damping = scheme;
  Simulation simulation(scene, relaxed.particles(), relaxed.box());
  simulation.start_shear({/*shear_rate=*/1.0, /*friction=*/0.3});
  constexpr long records = 100;
  const long interval = std::lround(0.2 / scene.time_step / records);
  std::vector<Observables> series;
  simulation.advance(records * interval, interval,
                     [&series](const Observables& o) { series.push_back(o); });
  double kinetic = 0.0, rotational = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
  for (std::size_t k = series.size() / 2; k < series.size(); ++k) {
    kinetic += series[k].kinetic_energy;
    rotational += series[k].rotational_kinetic_energy;
    xy += series[k].sigma_xy;
    yx += series[k].sigma_yx;
    yy += series[k].sigma_yy;
  }
  SpinMeasures m;
  m.rotational_share = rotational / kinetic;
  m.asymmetry_over_mu_b = std::fabs(xy - yx) / std::fabs(xy);
  std::printf(
      "scheme %d at %.2f of its bound (dt %.3g s): rotational share %.3g, asymmetry %.3g mu_b\n",
      static_cast<int>(scheme), factor, scene.time_step, m.rotational_share, m.asymmetry_over_mu_b);
  return m;
}

TEST(DampingBound, SpinsRingOnlyBeyondEachSchemesBound) {
  Simulation relaxed(crystal_scene());
  relaxed.start_relaxation();
  relaxed.advance(20000);
  for (const TangentialDamping scheme :
       {TangentialDamping::explicit_half_step, TangentialDamping::exponential_stick_mode}) {
    SCOPED_TRACE(static_cast<int>(scheme));
    const SpinMeasures below = shear_at(relaxed, scheme, 0.9);
    const SpinMeasures above = shear_at(relaxed, scheme, 1.1);
    EXPECT_LT(below.asymmetry_over_mu_b, 1e-5);
    EXPECT_GT(above.asymmetry_over_mu_b, 1e-4);
    EXPECT_LT(below.rotational_share, 0.25);
  }
}

}  // namespace
}  // namespace orowan::kernel
