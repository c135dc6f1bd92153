#pragma once
// Shear runs with the energy balance on (kernel/energy_balance.hpp), from a relaxed bicrystal,
// for the hard-case tests.

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>

#include "kernel/simulation.hpp"

namespace orowan::kernel::test {

// The bicrystal of `scene` after `steps` relaxation steps (its dislocation formed).
inline Simulation relaxed_bicrystal(const Scene& scene, long steps) {
  Simulation simulation(scene);
  simulation.start_relaxation();
  simulation.advance(steps);
  return simulation;
}

struct BalancedShear {
  EnergyBalance balance;
  std::optional<Failure> failure;
  Observables last;  // the final record
  long steps = 0;

  // |residual| / W_wall
  double relative_residual() const { return std::fabs(balance.residual()) / balance.wall_work; }
};

// Shears `relaxed` (a copy of its state) to `strain` at `time_step` with the energy balance on,
// recording (and so running the blow-up detector) every 1000 steps and at the end.
inline BalancedShear shear_with_energy_balance(const Simulation& relaxed,
                                               const ShearSettings& shear, double strain,
                                               double time_step) {
  Scene scene = relaxed.scene();
  scene.time_step = time_step;
  Simulation simulation(scene);
  simulation.restore(relaxed.checkpoint());
  simulation.start_shear(shear);
  simulation.enable_energy_balance(true);
  BalancedShear result;
  result.steps = std::lround(strain / (shear.shear_rate * time_step));
  const long record_interval = 1000;
  simulation.advance(result.steps - result.steps % record_interval, record_interval);
  simulation.advance(result.steps % record_interval, 1);
  result.balance = simulation.energy_balance();
  result.failure = simulation.failure();
  result.last = simulation.last_observables();
  return result;
}

// A readable summary of a run's balance, for failure messages.
inline std::string describe(const BalancedShear& run) {
  const EnergyBalance& b = run.balance;
  return fmt::format(
      "W_wall {:.5g} J = dK {:.4g} + dU_n {:.4g} + dU_t {:.4g} + D_n {:.5g} + D_t {:.5g} + "
      "residual {:.3g} ({:.3g} of W_wall) over {} steps{}",
      b.wall_work, b.kinetic_change, b.normal_elastic_change, b.tangential_elastic_change,
      b.normal_damping, b.tangential_dissipation, b.residual(), run.relative_residual(), b.steps,
      run.failure ? ", failed: " + run.failure->reason : "");
}

}  // namespace orowan::kernel::test
