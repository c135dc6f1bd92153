#pragma once
// Farming the runs of a campaign: the master on rank 0, workers on every other rank, or, with
// one rank, the whole campaign in one process.

#include <mpi.h>

#include <chrono>
#include <functional>
#include <string>

#include "engine/campaign/run_plan.hpp"
#include "engine/farm/bookkeeper.hpp"
#include "engine/farm/run_executor.hpp"
#include "engine/farm/run_report.hpp"
#include "engine/store/lock_file.hpp"
#include "engine/store/store.hpp"

namespace orowan::engine {

struct FarmSettings {
  std::string checkpoint_directory;
  // How long an idle rank sleeps between two MPI_Iprobe polls: short against a run, long
  // enough that an idle rank uses well under 1% of a core.
  std::chrono::milliseconds poll_interval{20};
  // A busy worker sends a heartbeat this often while its run steps; the master gives up on a
  // worker silent for worker_timeout (0: never), e.g. one stopped by SIGSTOP or hung in a
  // system call, which can neither finish its run nor join the store's collective close.
  std::chrono::milliseconds heartbeat_interval{5000};
  std::chrono::milliseconds worker_timeout{120000};
  RunInstruments instruments;  // what every run measures besides its results
  // Called on rank 0 with the report of every run that ended (done or failed), after the store
  // has recorded it.
  std::function<void(const RunReport&)> run_ended;
};

// interrupted: a stop signal; resource_fault: a worker's run hit one (Bookkeeper::resource_fault
// says which), the others were stopped; worker_lost: a worker fell silent (worker_timeout), the
// others were stopped, and only an abort of the job ends the silent one.
enum class FarmOutcome { complete, interrupted, resource_fault, worker_lost };

// Rank 0 of a job with workers: hands out runs, records their state, logs progress. Returns
// once every run is done or failed, or, after a stop request or a fault, once every worker
// still answering has checkpointed and reported.
FarmOutcome run_master(MPI_Comm communicator, Bookkeeper& bookkeeper, LockFile& lock,
                       const FarmSettings& settings);

// Every other rank: runs what the master assigns until it says quit.
void run_worker(MPI_Comm communicator, const Store& store, const RunPlan& plan,
                const FarmSettings& settings);

// One rank: master and worker in one process.
FarmOutcome run_serially(const Store& store, const RunPlan& plan, Bookkeeper& bookkeeper,
                         LockFile& lock, const FarmSettings& settings);

}  // namespace orowan::engine
