#include "engine/farm/run_executor.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "engine/checkpoint/checkpoint_file.hpp"
#include "engine/farm/run_driver.hpp"
#include "kernel/simulation.hpp"

namespace orowan::engine {
namespace {

using Clock = std::chrono::steady_clock;

// The relaxation's kernel state recomputed (deterministic: the state it ended in, bit for bit,
// since checkpoints and stop requests do not change a trajectory), and stored again.
kernel::Checkpoint recompute_relaxed_state(const PlannedRun& relaxation,
                                           const std::string& directory, const RunHooks& hooks) {
  kernel::Simulation simulation(relaxation.scene);
  simulation.start_relaxation();
  DriveHooks drive_hooks;
  // Asked for its side effects only (a worker's heartbeat; a stop request is remembered and
  // honoured at the shear run's first step): a relaxation is short.
  if (hooks.stop_requested)
    drive_hooks.stop_requested = [&] { return hooks.stop_requested(), false; };
  drive_run(simulation, recording_only(relaxation.steps, relaxation.record_interval), nullptr,
            drive_hooks);
  RunCheckpoint relaxed;
  relaxed.run_id = relaxation.id;
  relaxed.state = simulation.checkpoint();
  write_checkpoint_file(relaxed_state_path(directory, relaxation.id), relaxed);
  return std::move(relaxed.state);
}

// The state a shear run starts from: its relaxation's last kernel state, recomputed if its
// file is missing (the checkpoint directory removed) or damaged (moved aside first).
kernel::Checkpoint relaxed_state(const PlannedRun& relaxation, const std::string& directory,
                                 const RunHooks& hooks) {
  const std::string path = relaxed_state_path(directory, relaxation.id);
  try {
    if (std::optional<RunCheckpoint> stored = read_checkpoint_file(path, relaxation.id))
      return std::move(stored->state);
    spdlog::warn("the relaxed state of relaxation {} is missing ('{}'): recomputing it",
                 relaxation.id, path);
  } catch (const DamagedCheckpoint& damage) {
    const std::string aside = move_aside(path);
    spdlog::warn("damaged relaxed state of relaxation {}: {}; moved to '{}', recomputing it",
                 relaxation.id, damage.what(), aside);
  }
  return recompute_relaxed_state(relaxation, directory, hooks);
}

// The run's checkpoint, if it has a usable one; a damaged one is moved aside and the run
// starts again from its last good state (its relaxed state or its beginning).
std::optional<RunCheckpoint> usable_checkpoint(const PlannedRun& planned, const std::string& path) {
  try {
    return read_checkpoint_file(path, planned.id);
  } catch (const DamagedCheckpoint& damage) {
    const std::string aside = move_aside(path);
    spdlog::warn("damaged checkpoint of run {}: {}; moved to '{}', the run starts again from {}",
                 planned.id, damage.what(), aside,
                 planned.kind == RunKind::shear ? "its relaxed state" : "its beginning");
    return std::nullopt;
  }
}

}  // namespace

ExecutedRun execute_run(const RunPlan& plan, std::size_t run,
                        const std::string& checkpoint_directory, const RunHooks& hooks) {
  const PlannedRun& planned = plan.runs.at(run);
  const bool shear = planned.kind == RunKind::shear;
  const std::string checkpoint_path = run_checkpoint_path(checkpoint_directory, planned.id);
  const Clock::time_point started = Clock::now();

  ExecutedRun result;
  kernel::Simulation simulation(planned.scene);
  double wall_before = 0.0;
  if (std::optional<RunCheckpoint> checkpoint = usable_checkpoint(planned, checkpoint_path)) {
    simulation.restore(checkpoint->state);
    result.series = std::move(checkpoint->series);
    result.snapshots = std::move(checkpoint->snapshots);
    wall_before = checkpoint->wall_seconds;
    result.restarts = checkpoint->restarts + 1;
    spdlog::debug("run {}: resumed from its checkpoint at step {}", planned.id, simulation.step());
  } else if (shear) {
    simulation.restore(
        relaxed_state(plan.runs.at(planned.relaxation_index), checkpoint_directory, hooks));
    simulation.start_shear(planned.shear);
  } else {
    simulation.start_relaxation();
  }

  simulation.enable_phase_timers(hooks.instruments.phase_timers);
  const bool energy_balance = shear && hooks.instruments.energy_balance;
  if (energy_balance) simulation.enable_energy_balance(true);

  const auto wall_seconds = [&] {
    return wall_before + std::chrono::duration<double>(Clock::now() - started).count();
  };
  const auto write_checkpoint = [&](const std::string& path) {
    write_checkpoint_file(path, RunCheckpoint{.run_id = planned.id,
                                              .state = simulation.checkpoint(),
                                              .series = result.series,
                                              .snapshots = result.snapshots,
                                              .wall_seconds = wall_seconds(),
                                              .restarts = result.restarts});
  };

  const long first_step = simulation.step();
  const DriveSettings settings{.steps = planned.steps,
                               .record_interval = planned.record_interval,
                               .checkpoint_interval = planned.checkpoint_interval,
                               // The driver applies both to shear runs only (they need a series).
                               .adaptive_stop = planned.adaptive_stop,
                               .snapshot_interval = planned.snapshot_interval};
  const DriveHooks drive_hooks{.checkpoint =
                                   [&](long step, bool periodic) {
                                     write_checkpoint(checkpoint_path);
                                     if (periodic && hooks.checkpoint_written)
                                       hooks.checkpoint_written(step);
                                   },
                               .stop_requested = hooks.stop_requested,
                               .snapshot =
                                   [&](long step, double time) {
                                     result.snapshots.append(step, result.series.strain().back(),
                                                             time, particle_state(simulation));
                                   }};
  const DriveResult driven =
      drive_run(simulation, settings, shear ? &result.series : nullptr, drive_hooks);

  result.steps_done = simulation.step();
  result.steps_this_job = result.steps_done - first_step;
  result.wall_seconds = wall_seconds();
  if (hooks.instruments.phase_timers) result.phase_timers = simulation.phase_timers();
  if (energy_balance) result.energy_balance = simulation.energy_balance();
  if (driven.end == DriveEnd::interrupted) {
    result.outcome = RunOutcome::interrupted;
    return result;
  }
  result.failure = simulation.failure();
  result.outcome = result.failure ? RunOutcome::failed : RunOutcome::completed;
  result.converged = driven.end == DriveEnd::converged;
  result.stop_estimate = driven.stop_estimate;
  if (result.converged) {
    spdlog::debug("run {}: converged at step {} (strain {:.4g}): mu_b = {:.5g} +- {:.2g}",
                  planned.id, result.steps_done, result.series.strain().back(),
                  driven.stop_estimate->mu_b, driven.stop_estimate->error);
  }
  if (result.series.size() > 0) result.stop_strain = result.series.strain().back();
  result.state = particle_state(simulation);
  if (!shear && result.outcome == RunOutcome::completed) {
    write_checkpoint(relaxed_state_path(checkpoint_directory, planned.id));
  }
  result.wall_seconds = wall_seconds();
  return result;
}

}  // namespace orowan::engine
