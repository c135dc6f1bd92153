#include "engine/campaign/expected_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "engine/campaign/dislocation_speeds.hpp"
#include "engine/campaign/run_plan.hpp"
#include "kernel/bicrystal.hpp"
#include "stats/steady_value.hpp"

namespace orowan::engine {
namespace {

// Records per half-window below which the drift test never calls a window steady
// (minimum_half_window in engine/farm/stopping_rule.cpp, private there).
constexpr std::size_t minimum_half_window = 16;

// A continuous bound rounded up to whole steps; the slack keeps a bound that is a whole number
// of steps but comes out a rounding error above it from costing one step more.
long steps_at_least(double steps) {
  return static_cast<long>(std::ceil(steps - 1e-6));
}

// (b): fewest records whose final window_fraction holds 2 x minimum_half_window of them, with
// the window the stopping rule takes (the reducer's, stats::steady_window_begin).
long records_for_steady_window(double window_fraction) {
  const std::size_t needed = 2 * minimum_half_window;
  const auto window = [&](std::size_t records) {
    return records - stats::steady_window_begin(records, window_fraction);
  };
  auto records = static_cast<std::size_t>(std::ceil(static_cast<double>(needed) / window_fraction));
  while (records > needed && window(records - 1) >= needed) --records;
  while (window(records) < needed) ++records;
  return static_cast<long>(records);
}

// First check step at or after `step`.
long first_check_from(long step, long check_interval) {
  return (step + check_interval - 1) / check_interval * check_interval;
}

const AdaptiveStop& adaptive_settings(const PlannedRun& run) {
  if (run.kind != RunKind::shear || !run.adaptive_stop)
    throw std::invalid_argument("run " + run.id + ": not an adaptive shear run");
  return *run.adaptive_stop;
}

// max of (a) and (b), before rounding to a check step.
long min_strain_and_window_steps(const PlannedRun& run) {
  const AdaptiveStop& stop = adaptive_settings(run);
  const double strain_per_step = run.shear.shear_rate * run.scene.time_step;  // [1/step]
  const long strain_steps = steps_at_least(stop.min_strain / strain_per_step);
  const long window_steps = records_for_steady_window(stop.window_fraction) * run.record_interval;
  return std::max(strain_steps, window_steps);
}

// (d): steps for the final window_fraction of the run to span P dislocation passes.
long dislocation_pass_steps(const PlannedRun& run) {
  const AdaptiveStop& stop = adaptive_settings(run);
  const kernel::BicrystalGeometry geometry =
      kernel::bicrystal_geometry(run.scene.shape, run.scene.material);
  const double pass_steps = dislocation_pass_time(geometry, run.shear.shear_rate) /
                            run.scene.time_step;  // [steps per pass]
  return steps_at_least(window_dislocation_passes / stop.window_fraction * pass_steps);
}

}  // namespace

long earliest_stop_step(const PlannedRun& run) {
  const long check_interval = adaptive_settings(run).check_interval;
  return std::min(run.steps, first_check_from(min_strain_and_window_steps(run), check_interval));
}

long expected_steps(const PlannedRun& run) {
  if (run.kind != RunKind::shear || !run.adaptive_stop) return run.steps;
  const long needed = std::max(min_strain_and_window_steps(run), dislocation_pass_steps(run));
  return std::min(run.steps, first_check_from(needed, run.adaptive_stop->check_interval));
}

double expected_core_seconds(const PlannedRun& run, const KernelSpeed& speed) {
  return core_seconds(static_cast<double>(particle_count(run.scene.shape, run.scene.material)),
                      static_cast<double>(expected_steps(run)), is_frictional(run), speed);
}

}  // namespace orowan::engine
