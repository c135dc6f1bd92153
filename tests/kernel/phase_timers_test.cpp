// The per-phase timers of the step (kernel/phase_timers.hpp) observe without touching: a shear
// run of a small relaxed bicrystal (small_relaxed_crystal.hpp), with and without friction and
// with the energy balance on, gives the same trajectory bit for bit whether the timers are on
// or off. On, every phase the run passes through has a positive time (the rebuilds: 2000
// steps at shear rate 10 move the wall ~10 d, far beyond half the skin); off, none has.

#include <gtest/gtest.h>

#include <cstddef>

#include "kernel/simulation.hpp"
#include "small_relaxed_crystal.hpp"

namespace orowan::kernel::test {
namespace {

constexpr long shear_steps = 2000;
constexpr long record_interval = 100;

double phase_time(const Simulation& simulation, StepPhase phase) {
  return simulation.phase_timers().seconds[static_cast<std::size_t>(phase)];
}

TEST(PhaseTimers, TimedRunIsBitIdenticalAndEveryPhaseIsTimed) {
  const Simulation relaxed = small_relaxed_crystal();
  for (const double friction : {0.0, 0.3}) {
    for (const bool energy_balance : {false, true}) {
      Simulation plain = relaxed;
      Simulation timed = relaxed;
      timed.enable_phase_timers(true);
      for (Simulation* simulation : {&plain, &timed}) {
        simulation->start_shear({/*shear_rate=*/10.0, friction});
        simulation->enable_energy_balance(energy_balance);
        simulation->advance(shear_steps, record_interval);
        ASSERT_FALSE(simulation->failure());
      }
      const Particles& a = plain.particles();
      const Particles& b = timed.particles();
      EXPECT_EQ(a.x, b.x) << "mu_p " << friction;
      EXPECT_EQ(a.y, b.y);
      EXPECT_EQ(a.vx, b.vx);
      EXPECT_EQ(a.omega, b.omega);
      EXPECT_EQ(a.fx, b.fx);
      EXPECT_EQ(plain.last_observables().sigma_xy, timed.last_observables().sigma_xy);
      EXPECT_EQ(plain.phase_timers().total(), 0.0);
      for (const StepPhase phase : {StepPhase::kick_and_drift, StepPhase::wall,
                                    StepPhase::neighbours, StepPhase::forces, StepPhase::measure}) {
        EXPECT_GT(phase_time(timed, phase), 0.0) << step_phase_names[static_cast<int>(phase)];
      }
      if (energy_balance) {
        EXPECT_GT(phase_time(timed, StepPhase::energy_balance), 0.0);
        EXPECT_EQ(plain.energy_balance().residual(), timed.energy_balance().residual());
      }
    }
  }
}

}  // namespace
}  // namespace orowan::kernel::test
