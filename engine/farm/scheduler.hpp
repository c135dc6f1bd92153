#pragma once
// Which run goes next: the master's bookkeeping of run states, without MPI or I/O.
//
// Relaxations first; a shear run only once its relaxation is done; within each, the longest
// expected run first (PlannedRun::estimated_cost), so the campaign does not end waiting for
// one long run started last. A failed relaxation fails the shear runs that start from it.

#include <cstddef>
#include <optional>
#include <vector>

#include "engine/campaign/run_plan.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

using store_layout::RunStatus;

struct RunCounts {
  std::size_t pending = 0, running = 0, done = 0, failed = 0;
};

class Scheduler {
 public:
  // `status`: the store's state of every run of `plan`. Runs the store shows running were
  // interrupted (the campaign is not running now) and are pending again.
  Scheduler(const RunPlan& plan, std::vector<RunStatus> status);

  // The next run to start, now marked running; nothing if no run is ready.
  std::optional<std::size_t> next();
  // `run` ended; if it was a relaxation that failed, its pending shear runs fail too: returns
  // them (their state must be written).
  std::vector<std::size_t> finish(std::size_t run, bool succeeded);
  // `run` stopped before its end (interrupted): pending again.
  void release(std::size_t run);
  // Pending shear runs whose relaxation has failed (a store left so by a crash), now failed.
  std::vector<std::size_t> fail_orphans();

  RunStatus status(std::size_t run) const { return status_.at(run); }
  RunCounts counts() const;
  // Nothing pending or running.
  bool complete() const;

 private:
  const RunPlan& plan_;
  std::vector<RunStatus> status_;
  std::vector<std::size_t> order_;  // scheduling order
};

}  // namespace orowan::engine
