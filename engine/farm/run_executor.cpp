#include "engine/farm/run_executor.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "engine/checkpoint/checkpoint_file.hpp"
#include "kernel/simulation.hpp"

namespace orowan::engine {
namespace {

using Clock = std::chrono::steady_clock;

// The state a shear run starts from: its relaxation's last kernel state.
kernel::Checkpoint relaxed_state(const PlannedRun& relaxation, const std::string& directory) {
  const std::string path = relaxed_state_path(directory, relaxation.id);
  std::optional<RunCheckpoint> stored = read_checkpoint_file(path, relaxation.id);
  if (!stored) {
    throw std::runtime_error(fmt::format(
        "the relaxed state of relaxation {} is missing ('{}'); run the campaign again to "
        "recompute it",
        relaxation.id, path));
  }
  return std::move(stored->state);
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
  if (std::optional<RunCheckpoint> checkpoint = read_checkpoint_file(checkpoint_path, planned.id)) {
    simulation.restore(checkpoint->state);
    result.series = std::move(checkpoint->series);
    result.snapshots = std::move(checkpoint->snapshots);
    wall_before = checkpoint->wall_seconds;
    result.restarts = checkpoint->restarts + 1;
    spdlog::debug("run {}: resumed from its checkpoint at step {}", planned.id, simulation.step());
  } else if (shear) {
    simulation.restore(relaxed_state(plan.runs.at(planned.relaxation_index), checkpoint_directory));
    simulation.start_shear(planned.shear);
  } else {
    simulation.start_relaxation();
  }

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
  // The time of the latest record: a snapshot step is a record step, so it is the snapshot's.
  double record_time = 0.0;
  const kernel::Simulation::Recorder recorder = [&](const kernel::Observables& observables) {
    if (!shear) return;
    result.series.append(observables);
    record_time = observables.time;
  };
  const long snapshot_interval = shear ? planned.snapshot_interval : 0;

  const std::optional<AdaptiveStop> adaptive = shear ? planned.adaptive_stop : std::nullopt;
  const auto last_strain = [&] { return result.series.columns[1].back(); };
  static_assert(store_layout::observables[1] == "strain");

  const long first_step = simulation.step();
  // One step per call: a stop request is honoured at the next step. The recorder and the
  // record test use the phase's step count, so this equals advance(steps) bit for bit.
  while (simulation.step() < planned.steps && !simulation.failure()) {
    simulation.advance(1, planned.record_interval, recorder);
    if (simulation.failure()) break;
    const long step = simulation.step();
    if (is_snapshot_step(snapshot_interval, step)) {
      result.snapshots.append(step, last_strain(), record_time, particle_state(simulation));
    }
    if (adaptive && is_check_step(*adaptive, step, planned.steps)) {
      const MuBEstimate estimate = estimate_mu_b(result.series, adaptive->window_fraction);
      if (has_converged(*adaptive, estimate, last_strain())) {
        result.converged = true;
        result.stop_estimate = estimate;
        spdlog::debug("run {}: converged at step {} (strain {:.4g}): mu_b = {:.5g} +- {:.2g}",
                      planned.id, step, last_strain(), estimate.mu_b, estimate.error);
        break;
      }
    }
    const bool periodic =
        planned.checkpoint_interval > 0 && step % planned.checkpoint_interval == 0;
    if (step < planned.steps && periodic) {
      write_checkpoint(checkpoint_path);
      if (hooks.checkpoint_written) hooks.checkpoint_written(step);
    }
    if (step < planned.steps && hooks.stop_requested && hooks.stop_requested()) {
      if (!periodic) write_checkpoint(checkpoint_path);
      result.outcome = RunOutcome::interrupted;
      result.steps_done = step;
      result.steps_this_job = step - first_step;
      result.wall_seconds = wall_seconds();
      return result;
    }
  }

  result.steps_done = simulation.step();
  result.steps_this_job = result.steps_done - first_step;
  result.failure = simulation.failure();
  result.outcome = result.failure ? RunOutcome::failed : RunOutcome::completed;
  if (result.series.size() > 0) result.stop_strain = last_strain();
  if (adaptive && !result.failure && !result.converged && result.series.size() > 0) {
    result.stop_estimate = estimate_mu_b(result.series, adaptive->window_fraction);
  }
  result.state = particle_state(simulation);
  if (!shear && result.outcome == RunOutcome::completed) {
    write_checkpoint(relaxed_state_path(checkpoint_directory, planned.id));
  }
  result.wall_seconds = wall_seconds();
  return result;
}

}  // namespace orowan::engine
