#pragma once
// `orowan run`: a campaign from its YAML file into its store, on every rank of the job.
//
// In order, every rank alike (rank 0 decides, the others follow its broadcast decision):
//   1. read and validate the campaign (rank 0 reads the file, every rank parses the same text);
//   2. take the store's lock (rank 0; lock_file.hpp);
//   3. compare the campaign with the store's (campaign_compatibility.hpp): no store yet ->
//      create it; the same campaign -> resume; new grid values -> extend (store_extension.hpp);
//      anything else -> refuse; a store written by another build is refused unless
//      allow_other_build (build_provenance.hpp);
//   4. check that the store's file system holds what the campaign will write (space_needed.hpp);
//   5. farm the runs that are not done (farm.hpp) and close the store.
// A new store is created under `<store>.new` and renamed into place only once it has been
// flushed and closed, so the store path never holds a file that cannot be opened.

#include <mpi.h>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

#include "engine/farm/run_executor.hpp"
#include "engine/farm/run_report.hpp"

namespace orowan::engine {

// The store holds another campaign. what() says what differs.
struct ForeignStore : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The store was written by another build of orowan (build_provenance.hpp), and continuing it
// was not asked for. what() names both builds.
struct OtherBuildStore : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CampaignRunOptions {
  std::string campaign_path;  // the file to read, or with campaign_text the name errors give
  std::string campaign_text;  // non-empty: the campaign itself (`orowan simulate` writes one)
  std::string store_path;     // empty: the campaign's `store`
  bool allow_unstable_time_step = false;
  bool allow_other_build = false;  // resume or extend a store written by another build
  std::chrono::milliseconds poll_interval{20};
  std::chrono::milliseconds worker_timeout{120000};  // farm.hpp; 0: never give up on a worker
  RunInstruments instruments;                        // what every run measures besides its results
  std::function<void(const RunReport&)> run_ended;   // rank 0: each run that ended
};

// resource_fault: a write the storage refused (or memory) stopped the campaign, every other
// run checkpointed where it could; rank 0 has logged the cause. A worker that stops answering
// ends the job in MPI_Abort with exit code 6 (farm.hpp), after the others have checkpointed.
enum class CampaignRunResult { complete, interrupted, resource_fault };

// Exit codes of a job that rank 0 has to end with MPI_Abort (no collective close is possible
// any more); the same numbers as `orowan run`'s (app/commands.hpp, which checks they agree).
inline constexpr int internal_error_abort_code = 1;
inline constexpr int resource_fault_abort_code = 5;  // an error on rank 0 the storage caused
inline constexpr int worker_lost_abort_code = 6;     // a worker stopped answering

// Collective over `world`. Throws the same exception on every rank: CampaignError (bad
// campaign), ForeignStore, OtherBuildStore, StoreError (unusable store), StoreBusy (lock held by a
// live run), StorageFault (too little free space to start, storage_fault.hpp).
CampaignRunResult run_campaign(const CampaignRunOptions& options, MPI_Comm world);

}  // namespace orowan::engine
