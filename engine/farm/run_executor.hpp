#pragma once
// One run of the plan on the embedded kernel, from its start or its latest checkpoint to its
// end, a failure, or a stop request.
//
// Results depend only on the run's parameters: a relaxation starts from the bicrystal of its
// scene; a shear run restores the complete kernel state its relaxation ended in (the relaxed
// state file, checkpoint_file.hpp) into a Simulation of the same scene and starts shearing.
// A run resumed from a checkpoint restores every array of the kernel's state and continues
// bit for bit. Checkpoints are written when the run's step count reaches a multiple of its
// checkpoint interval, and at once (at the step in progress) when a stop is requested.
//
// An adaptive shear run (PlannedRun::adaptive_stop) evaluates the stopping rule
// (stopping_rule.hpp) on its recorded series right after each check step, before that step's
// checkpoint: the decision reads nothing but the series, which checkpoints carry, so a resumed
// run stops at the same step as an uninterrupted one, on any number of ranks.
//
// A shear run with snapshots (PlannedRun::snapshot_interval) takes each right after its step,
// before that step's stopping check and checkpoint; the checkpoint carries those taken so far,
// so a resumed run ends with the same snapshots as an uninterrupted one.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "engine/campaign/run_plan.hpp"
#include "engine/farm/run_report.hpp"
#include "engine/farm/stopping_rule.hpp"
#include "engine/store/particle_state.hpp"
#include "engine/store/recorded_series.hpp"
#include "engine/store/snapshot_series.hpp"
#include "kernel/energy_balance.hpp"
#include "kernel/failure.hpp"
#include "kernel/phase_timers.hpp"

namespace orowan::engine {

// What to measure besides the run's own results; neither changes its trajectory (the energy
// meter only adds work integrals, tests/hard/energy_balance_test.cpp).
struct RunInstruments {
  bool phase_timers = false;    // wall-clock time per phase of the step (kernel/phase_timers.hpp)
  bool energy_balance = false;  // shear runs: the energy balance (kernel/energy_balance.hpp)
};

struct RunHooks {
  std::function<bool()> stop_requested;               // asked after every step
  std::function<void(long step)> checkpoint_written;  // after each periodic checkpoint
  RunInstruments instruments;
};

struct ExecutedRun {
  RunOutcome outcome = RunOutcome::completed;
  long steps_done = 0;
  std::optional<kernel::Failure> failure;
  RecordedSeries series;      // shear runs: every record from step 0 on
  SnapshotSeries snapshots;   // shear runs with a snapshot interval: every snapshot taken
  ParticleState state;        // at the end: relaxed state or final configuration
  double wall_seconds = 0.0;  // over every job that worked on the run
  std::int64_t restarts = 0;
  long steps_this_job = 0;
  // Adaptive shear runs: whether the rule stopped the run before its planned steps, and the
  // estimate at the last record (at the stop, or at the end of a run that never converged).
  bool converged = false;
  std::optional<MuBEstimate> stop_estimate;
  double stop_strain = std::numeric_limits<double>::quiet_NaN();  // of the last record (shear)
  // When asked for (RunInstruments), over the steps of this job only (a resumed run's earlier
  // jobs are not included).
  std::optional<kernel::PhaseTimers> phase_timers;
  std::optional<kernel::EnergyBalance> energy_balance;  // shear runs
};

// Runs plan.runs[run], with its checkpoints in `checkpoint_directory`.
ExecutedRun execute_run(const RunPlan& plan, std::size_t run,
                        const std::string& checkpoint_directory, const RunHooks& hooks);

}  // namespace orowan::engine
