#pragma once
// The master's authoritative state of the campaign: the scheduler, the state columns of the
// run table (written only here, only by the master rank) and the progress log.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/campaign/run_plan.hpp"
#include "engine/farm/progress.hpp"
#include "engine/farm/run_report.hpp"
#include "engine/farm/scheduler.hpp"
#include "engine/farm/worker_fault.hpp"
#include "engine/store/store.hpp"

namespace orowan::engine {

class Bookkeeper {
 public:
  // Reads the state of every run from `store`. A relaxation marked done whose relaxed state
  // file is missing from `checkpoint_directory` while shear runs still need it is run again
  // (deterministic: it stores the same results).
  Bookkeeper(const Store& store, const RunPlan& plan, const std::string& checkpoint_directory);

  // The next run to hand out (now `running` in the store), if one is ready.
  std::optional<std::size_t> start_next();
  void checkpointed(std::size_t run, long steps_done);
  void finish(const RunReport& report);
  // A run that threw (worker_fault.hpp): a resource fault leaves it at its last checkpoint
  // (pending, retried on resume) and is remembered as the campaign's reason to stop; a data
  // fault marks it failed with the cause.
  void fault(const WorkerFault& fault);
  // The cause of the first resource fault of this job, if there was one.
  const std::optional<std::string>& resource_fault() const { return resource_fault_; }

  bool complete() const { return scheduler_.complete(); }
  const std::string& run_id(std::size_t run) const { return plan_.runs.at(run).id; }
  RunCounts counts() const { return scheduler_.counts(); }
  void log_progress_if_due();
  void log_summary();

 private:
  void write(std::size_t run);
  // Adds the particle-steps `run` computed since its last known step to the throughput.
  void count_steps(std::size_t run, long steps_done);
  double remaining_particle_steps() const;

  const Store& store_;
  const RunPlan& plan_;
  std::vector<RunRecord> records_;
  Scheduler scheduler_;
  Progress progress_;
  std::optional<std::string> resource_fault_;
};

}  // namespace orowan::engine
