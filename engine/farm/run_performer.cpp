#include "engine/farm/run_performer.hpp"

#include "engine/campaign/cost_model.hpp"
#include "engine/checkpoint/checkpoint_file.hpp"
#include "engine/mpi/communicator.hpp"
#include "engine/store/utc_time.hpp"

namespace orowan::engine {

RunReport perform_run(const Store& store, const RunPlan& plan, std::size_t run,
                      const std::string& checkpoint_directory, const RunHooks& hooks, int rank) {
  const PlannedRun& planned = plan.runs.at(run);
  const ExecutedRun executed = execute_run(plan, run, checkpoint_directory, hooks);
  const double particles =
      static_cast<double>(particle_count(planned.scene.shape, planned.scene.material));

  RunReport report;
  report.run = run;
  report.outcome = executed.outcome;
  report.record.steps_done = executed.steps_done;
  if (executed.outcome == RunOutcome::interrupted) {
    report.record.status = RunStatus::pending;
    return report;
  }

  // Results first, then the report: a crash in between leaves the run `running` in the
  // store, and the next job recomputes the same results.
  const std::size_t shear_row = run - plan.relaxation_count;
  if (planned.kind == RunKind::shear) {
    store.series().write(shear_row, executed.series);
    store.final_states().write(shear_row, executed.state);
    if (store.has_snapshots()) store.snapshots().write(shear_row, executed.snapshots);
  } else {
    store.relaxed().write(run, executed.state);
  }
  remove_checkpoint_file(run_checkpoint_path(checkpoint_directory, planned.id));

  RunRecord& record = report.record;
  record.series_length = static_cast<std::int64_t>(executed.series.size());
  if (executed.failure) {
    record.status = RunStatus::failed;
    record.failure_step = executed.failure->step;
    record.failure_reason = executed.failure->reason;
    record.stop_reason = "failed";
  } else {
    record.status = RunStatus::done;
    record.stop_reason = executed.converged ? "converged" : "completed";
  }
  record.stop_strain = executed.stop_strain;
  if (executed.stop_estimate) {
    record.stop_mu_b = executed.stop_estimate->mu_b;
    record.stop_relative_error = executed.stop_estimate->relative_error;
  }
  report.provenance = ProvenanceRecord{
      .host = mpi::processor_name(),
      .rank = rank,
      .wall_seconds = executed.wall_seconds,
      .particle_steps_per_second =
          executed.wall_seconds > 0.0
              ? particles * static_cast<double>(executed.steps_done) / executed.wall_seconds
              : 0.0,
      .finished_utc = utc_now(),
      .restarts = executed.restarts};
  if (executed.phase_timers) report.provenance.phase_seconds = executed.phase_timers->seconds;
  report.energy_balance = executed.energy_balance;
  return report;
}

}  // namespace orowan::engine
