// The campaign in one process (farm.hpp): `orowan run` started without mpirun, or with -np 1.

#include "engine/farm/farm.hpp"
#include "engine/farm/run_performer.hpp"
#include "engine/farm/stop_signals.hpp"

namespace orowan::engine {

FarmOutcome run_serially(const Store& store, const RunPlan& plan, Bookkeeper& bookkeeper,
                         LockFile& lock, const FarmSettings& settings) {
  bool interrupted = false;
  while (!interrupted && !StopSignals::requested()) {
    const std::optional<std::size_t> run = bookkeeper.start_next();
    if (!run) break;
    const RunHooks hooks{.stop_requested =
                             [&] {
                               lock.heartbeat();
                               return StopSignals::requested();
                             },
                         .checkpoint_written =
                             [&](long step) {
                               bookkeeper.checkpointed(*run, step);
                               bookkeeper.log_progress_if_due();
                             },
                         .instruments = settings.instruments};
    RunReport report;
    try {
      report = perform_run(store, plan, *run, settings.checkpoint_directory, hooks, /*rank=*/0);
    } catch (...) {
      // As a worker would report it (worker_fault.hpp): a resource fault stops the campaign.
      bookkeeper.fault(current_fault(*run));
      if (bookkeeper.resource_fault()) break;
      continue;
    }
    bookkeeper.finish(report);
    interrupted = report.outcome == RunOutcome::interrupted;
    if (!interrupted && settings.run_ended) settings.run_ended(report);
    bookkeeper.log_progress_if_due();
  }
  bookkeeper.log_summary();
  if (bookkeeper.resource_fault()) return FarmOutcome::resource_fault;
  return bookkeeper.complete() ? FarmOutcome::complete : FarmOutcome::interrupted;
}

}  // namespace orowan::engine
