#include "app/campaign_job.hpp"

#include <mpi.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "app/commands.hpp"
#include "app/logging.hpp"
#include "app/output_location.hpp"
#include "engine/campaign/campaign.hpp"
#include "engine/farm/stop_signals.hpp"
#include "engine/mpi/environment.hpp"
#include "engine/store/lock_file.hpp"
#include "engine/store/storage_fault.hpp"
#include "engine/store/store.hpp"

namespace orowan::app {
namespace {

static_assert(engine::internal_error_abort_code == internal_error);
static_assert(engine::resource_fault_abort_code == resource_fault);
static_assert(engine::worker_lost_abort_code == worker_lost);

// This process's rank as the launcher announces it, for use before MPI_Init (0 without one).
int launcher_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* value = std::getenv(name)) return std::atoi(value);
  return 0;
}

// A campaign error where the user can find it: in the file, or for a generated campaign in
// the keys it names (which are the generating command's option names).
void log_campaign_error(const engine::CampaignError& error,
                        const engine::CampaignRunOptions& options, const JobInputNames& names) {
  if (options.campaign_text.empty()) {
    log_input_error(error.location(), error.problem());
  } else {
    log_input_error(names.generated_campaign, error.problem());
  }
}

engine::Campaign read_campaign(const engine::CampaignRunOptions& options) {
  if (!options.campaign_text.empty()) {
    return engine::parse_campaign(options.campaign_text, options.campaign_path,
                                  options.allow_unstable_time_step);
  }
  return engine::load_campaign(options.campaign_path, options.allow_unstable_time_step);
}

// Bad input found before MPI starts, so that every rank exits 2 at once, without an MPI job to
// abort: a campaign that does not validate, a store that cannot be written. Every rank reads
// the campaign file (the command line already requires it to exist); rank 0 says what is wrong.
int check_before_mpi(const engine::CampaignRunOptions& options, const JobInputNames& names) {
  const bool speaks = launcher_rank() == 0;
  std::string store_path = options.store_path;
  try {
    const engine::Campaign campaign = read_campaign(options);
    if (store_path.empty()) store_path = campaign.store;
  } catch (const engine::CampaignError& error) {
    if (speaks) log_campaign_error(error, options, names);
    return bad_input;
  }
  if (const auto reason = read_only_store_reason(store_path)) {
    if (speaks) spdlog::error("cannot write the store {}: {}", store_path, *reason);
    return resource_fault;
  }
  if (const auto reason = unwritable_store_reason(store_path)) {
    if (speaks) {
      if (options.store_path.empty()) {
        log_input_error(
            options.campaign_path,
            fmt::format("store: {}: cannot write the store there: {}", store_path, *reason));
      } else {
        log_input_error(names.store_option,
                        fmt::format("{}: cannot write the store there: {}", store_path, *reason));
      }
    }
    return bad_input;
  }
  return done;
}

}  // namespace

int run_campaign_job(const engine::CampaignRunOptions& options, const JobInputNames& names) {
  // Installed for the whole command: a stop signal arriving while MPI starts or finalises, or
  // after the last run, is noted instead of killing the process.
  const engine::StopSignals stop_signals;
  if (const int refused = check_before_mpi(options, names); refused != done) {
    // mpirun aborts the whole job at the first rank that exits non-zero, so a silent rank that
    // exits at once can kill rank 0 before its line reaches the log: the others wait a moment.
    if (launcher_rank() != 0) std::this_thread::sleep_for(std::chrono::milliseconds(500));
    return refused;
  }
  const orowan::mpi::Environment mpi_environment;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // The master (rank 0) tells the campaign's story; workers speak only of problems.
  spdlog::set_pattern(fmt::format("[%H:%M:%S.%e] [rank {}] [%^%l%$] %v", rank));
  if (rank != 0 && spdlog::get_level() < spdlog::level::warn) {
    spdlog::set_level(spdlog::level::warn);
  }
  const auto report = [&](const std::exception& error) {
    if (rank == 0) spdlog::error("{}", error.what());
  };
  try {
    switch (engine::run_campaign(options, MPI_COMM_WORLD)) {
      case engine::CampaignRunResult::complete:
        return done;
      case engine::CampaignRunResult::resource_fault:
        return resource_fault;
      case engine::CampaignRunResult::interrupted:
        break;
    }
    return interrupted;
  } catch (const engine::CampaignError& error) {
    if (rank == 0) log_campaign_error(error, options, names);
    return bad_input;
  } catch (const engine::ForeignStore& error) {
    report(error);
    return bad_input;
  } catch (const engine::OtherBuildStore& error) {
    report(error);
    return bad_input;
  } catch (const engine::StoreError& error) {
    report(error);
    return bad_input;
  } catch (const engine::StoreBusy& error) {
    report(error);
    return store_busy;
  } catch (const engine::StorageFault& error) {
    report(error);
    return resource_fault;
  } catch (const std::exception& error) {
    // Possibly on one rank only: the others may wait for it forever, so stop them all.
    spdlog::error("internal error: {}", error.what());
    if (ranks > 1) MPI_Abort(MPI_COMM_WORLD, internal_error);
    return internal_error;
  }
}

}  // namespace orowan::app
