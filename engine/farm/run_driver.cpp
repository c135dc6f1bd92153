#include "engine/farm/run_driver.hpp"

#include "engine/store/snapshot_series.hpp"

namespace orowan::engine {

DriveResult drive_run(kernel::Simulation& simulation, const DriveSettings& settings,
                      RecordedSeries* series, const DriveHooks& hooks) {
  // The time of the latest record: a snapshot step is a record step, so it is the snapshot's.
  double record_time = 0.0;
  const kernel::Simulation::Recorder recorder = [series,
                                                 &record_time](const kernel::Observables& o) {
    if (!series) return;
    append(*series, o);
    record_time = o.time;
  };
  const long snapshot_interval = series ? settings.snapshot_interval : 0;
  const std::optional<AdaptiveStop> adaptive = series ? settings.adaptive_stop : std::nullopt;
  DriveResult result;
  while (simulation.step() < settings.steps) {
    simulation.advance(1, settings.record_interval, recorder);
    if (simulation.failure()) {
      result.end = DriveEnd::failed;
      return result;
    }
    const long step = simulation.step();
    if (hooks.snapshot && is_snapshot_step(snapshot_interval, step))
      hooks.snapshot(step, record_time);
    if (adaptive && is_check_step(*adaptive, step, settings.steps)) {
      const MuBEstimate estimate = estimate_mu_b(*series, adaptive->window_fraction);
      if (has_converged(*adaptive, estimate, series->strain().back())) {
        result.end = DriveEnd::converged;
        result.stop_estimate = estimate;
        return result;
      }
    }
    if (step == settings.steps) break;
    const bool periodic =
        settings.checkpoint_interval > 0 && step % settings.checkpoint_interval == 0;
    if (periodic && hooks.checkpoint) hooks.checkpoint(step, true);
    if (hooks.stop_requested && hooks.stop_requested()) {
      if (!periodic && hooks.checkpoint) hooks.checkpoint(step, false);
      result.end = DriveEnd::interrupted;
      return result;
    }
  }
  if (adaptive && series->size() > 0) {
    result.stop_estimate = estimate_mu_b(*series, adaptive->window_fraction);
  }
  return result;
}

}  // namespace orowan::engine
