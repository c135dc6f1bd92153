#pragma once
// The loop every run goes through: a phase of the kernel (relaxation or shear, already started
// or restored) from its current step to its planned steps, recording its observables, stopping
// it adaptively, checkpointing it and honouring stop requests. The engine's runs (and so
// `orowan simulate`), the speed-against-error benchmark and the tests that shear a crystal all
// drive the kernel through it, so the stepping, the record test and the stopping rule exist
// once.
//
// The order after each step: snapshot, stopping check, checkpoint, stop request.
// One step per call to the kernel: a stop request is honoured at the next step. The record
// test uses the phase's step count, so this equals Simulation::advance(steps, record_interval)
// bit for bit.

#include <functional>
#include <optional>

#include "engine/campaign/campaign.hpp"
#include "engine/farm/stopping_rule.hpp"
#include "engine/store/recorded_series.hpp"
#include "kernel/simulation.hpp"

namespace orowan::engine {

struct DriveSettings {
  long steps = 0;                // the phase ends when the simulation's step count reaches it
  long record_interval = 0;      // steps between records (the kernel measures at these steps)
  long checkpoint_interval = 0;  // steps between periodic checkpoints; 0: none
  // Shear runs: evaluated on the series right after each check step, before that step's
  // checkpoint, so a resumed run stops where an uninterrupted one does.
  std::optional<AdaptiveStop> adaptive_stop;
  // Shear runs: steps between snapshots (snapshot_series.hpp), a multiple of record_interval;
  // 0: none. Taken right after the step, before its stopping check and checkpoint.
  long snapshot_interval = 0;
};

// A phase that steps and records only: no checkpoints, no stopping rule, no snapshots.
inline DriveSettings recording_only(long steps, long record_interval) {
  DriveSettings settings;
  settings.steps = steps;
  settings.record_interval = record_interval;
  return settings;
}

struct DriveHooks {
  // Write a checkpoint of the run at `step`: a periodic one, or (periodic false) the one of a
  // stop request between two periodic ones.
  std::function<void(long step, bool periodic)> checkpoint;
  std::function<bool()> stop_requested;  // asked after every step before the last
  // Take the snapshot of shear step `step`, recorded at `time` [s] since the shear began.
  std::function<void(long step, double time)> snapshot;
};

enum class DriveEnd { completed, converged, failed, interrupted };

struct DriveResult {
  DriveEnd end = DriveEnd::completed;
  // Adaptive runs: the estimate at the stop, or at the last record of a run that never
  // converged (none after a failure).
  std::optional<MuBEstimate> stop_estimate;
};

// Advances `simulation` to `settings.steps`, appending every record to `series` (nullptr: the
// records are measured, for the health check, and dropped; without a series there is no
// stopping rule and no snapshot, as in a relaxation). After an interruption the last
// checkpoint is at the step reached (written then if the periodic one was not).
DriveResult drive_run(kernel::Simulation& simulation, const DriveSettings& settings,
                      RecordedSeries* series, const DriveHooks& hooks = {});

}  // namespace orowan::engine
