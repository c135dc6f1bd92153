#include "engine/farm/campaign_runner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/campaign_compatibility.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/campaign/spin_warning.hpp"
#include "engine/checkpoint/checkpoint_file.hpp"
#include "engine/checkpoint/space_needed.hpp"
#include "engine/farm/bookkeeper.hpp"
#include "engine/farm/farm.hpp"
#include "engine/farm/stop_signals.hpp"
#include "engine/farm/worker_fault.hpp"
#include "engine/mpi/communicator.hpp"
#include "engine/mpi/environment.hpp"
#include "engine/store/build_provenance.hpp"
#include "engine/store/kernel_path_provenance.hpp"
#include "engine/store/lock_file.hpp"
#include "engine/store/storage_fault.hpp"
#include "engine/store/store.hpp"
#include "engine/store/store_extension.hpp"

namespace orowan::engine {
namespace {

enum class ErrorKind : int {
  none = 0,
  campaign,
  foreign,
  other_build,
  store,
  busy,
  storage,
  other
};

// Runs `action` on rank 0 only; an exception there is rethrown, as the same type with the
// same message, on every rank.
void on_root(const mpi::Communicator& communicator, const std::function<void()>& action) {
  int kind = static_cast<int>(ErrorKind::none);
  std::string message, location;  // location: of a CampaignError only
  if (communicator.is_root()) {
    try {
      action();
    } catch (const CampaignError& error) {
      kind = static_cast<int>(ErrorKind::campaign), location = error.location(),
      message = error.problem();
    } catch (const ForeignStore& error) {
      kind = static_cast<int>(ErrorKind::foreign), message = error.what();
    } catch (const OtherBuildStore& error) {
      kind = static_cast<int>(ErrorKind::other_build), message = error.what();
    } catch (const StoreError& error) {
      kind = static_cast<int>(ErrorKind::store), message = error.what();
    } catch (const StoreBusy& error) {
      kind = static_cast<int>(ErrorKind::busy), message = error.what();
    } catch (const StorageFault& error) {
      kind = static_cast<int>(ErrorKind::storage), message = error.what();
    } catch (const std::exception& error) {
      kind = static_cast<int>(ErrorKind::other), message = error.what();
    }
  }
  communicator.broadcast(kind);
  if (kind == static_cast<int>(ErrorKind::none)) return;
  communicator.broadcast(message);
  communicator.broadcast(location);
  switch (static_cast<ErrorKind>(kind)) {
    case ErrorKind::campaign:
      throw CampaignError(location, message);
    case ErrorKind::foreign:
      throw ForeignStore(message);
    case ErrorKind::other_build:
      throw OtherBuildStore(message);
    case ErrorKind::store:
      throw StoreError(message);
    case ErrorKind::busy:
      throw StoreBusy(message);
    case ErrorKind::storage:
      throw StorageFault(message);
    default:
      throw std::runtime_error(message);
  }
}

std::string read_text(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw CampaignError(path, "cannot read the campaign file");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

enum class StorePlan : int { create = 0, resume = 1, extend = 2 };

// The store's campaign against the requested one. The stored text is parsed with the same
// time-step licence as the request, so a store made with --allow-unstable-time-step resumes.
CampaignComparison compare_with_store(const Store& store, const Campaign& campaign,
                                      bool allow_unstable_time_step) {
  return compare_with_stored(store.campaign_yaml(), store.path() + ":/campaign/yaml", campaign,
                             allow_unstable_time_step);
}

// Refuses to continue a store written by `store_commit` if that is another build, unless asked
// to; says so if asked.
void check_build(const std::string& store_path, const std::string& store_commit,
                 bool allow_other_build) {
  const std::string refusal = other_build_refusal(store_path, store_commit);
  if (refusal.empty()) return;
  if (!allow_other_build) throw OtherBuildStore(refusal);
  spdlog::warn("continuing with another build (--allow-other-build): {}", refusal);
}

// Once every run has ended, nothing resumes: the relaxed states kept for shear runs still to
// start (relaxed/*.h5) go, and the folders with them if nothing else is left. Files a resume
// found damaged and moved aside (*.damaged, *.damaged.2, ...) stay for the user to look at.
void remove_finished_checkpoints(const std::string& checkpoints) {
  std::error_code ignored;
  const std::filesystem::path relaxed = std::filesystem::path(checkpoints) / "relaxed";
  for (const auto& entry : std::filesystem::directory_iterator(relaxed, ignored))
    if (entry.path().extension() == ".h5") std::filesystem::remove(entry.path(), ignored);
  std::filesystem::remove(relaxed, ignored);      // only if empty
  std::filesystem::remove(checkpoints, ignored);  // only if empty
}

// Which runs continue from a checkpoint, and from which step: a user who stopped a job sees
// that the work is not lost (the steps are those of the last checkpoint the run table holds).
void log_resumed_runs(const Store& stored) {
  const std::vector<std::string> ids = stored.runs().ids();
  const std::vector<RunRecord> records = stored.runs().records();
  std::size_t resumed = 0, done = 0;
  for (std::size_t row = 0; row < records.size(); ++row) {
    const RunRecord& record = records[row];
    if (record.status == RunStatus::done || record.status == RunStatus::failed) {
      ++done;
    } else if (record.steps_done > 0) {
      ++resumed;
      spdlog::info("  run {} (row {}) resumes from step {}", ids[row], row, record.steps_done);
    }
  }
  spdlog::info("{} runs ended before, {} resume from a checkpoint, {} start afresh", done, resumed,
               records.size() - done - resumed);
}

// Create, resume or extend; `previous_commit` is set to the commit of the build that wrote an
// existing store, `kernel_path` to the kernel path it recorded (empty if none).
StorePlan decide(const std::string& store_path, const Campaign& campaign,
                 const CampaignRunOptions& options, std::string& previous_commit,
                 std::string& kernel_path) {
  if (!std::filesystem::exists(store_path)) return StorePlan::create;
  const Store stored = Store::open_serial(store_path);
  const CampaignComparison comparison =
      compare_with_store(stored, campaign, options.allow_unstable_time_step);
  previous_commit = store_build_commit(stored.file());
  kernel_path = store_kernel_path(stored.file());
  if (comparison.relation != CampaignRelation::foreign)
    check_build(store_path, previous_commit, options.allow_other_build);
  switch (comparison.relation) {
    case CampaignRelation::same:
      spdlog::info("resuming the campaign '{}' in {}", campaign.name, store_path);
      log_resumed_runs(stored);
      return StorePlan::resume;
    case CampaignRelation::extension:
      spdlog::info("extending the campaign '{}' in {}: {}", campaign.name, store_path,
                   comparison.reason);
      return StorePlan::extend;
    case CampaignRelation::foreign:
      break;
  }
  throw ForeignStore(fmt::format(
      "{} holds another campaign than {}: {}. Point `store` (or --store) at a new file, or run "
      "the store's own campaign (its text is in {}:/campaign/yaml)",
      store_path, campaign.source_path, comparison.reason, store_path));
}

// Keeps the store as it was before an extension in `<store>.previous` (a hard link, or a copy
// where the file system has none), so that the rename of the new store over it stays atomic.
void keep_previous_version(const std::string& store_path) {
  const std::string previous = store_path + ".previous";
  std::filesystem::remove(previous);
  std::error_code no_link;
  std::filesystem::create_hard_link(store_path, previous, no_link);
  if (no_link) std::filesystem::copy_file(store_path, previous);
}

// Creates the store for `plan` beside its final path, copies the old store's runs into it when
// extending, and moves it into place (collective).
void build_store(const mpi::Communicator& communicator, const std::string& store_path,
                 const Campaign& campaign, const RunPlan& plan, StorePlan how) {
  const std::string fresh_path = store_path + ".new";
  Store fresh = Store::create(communicator.get(), fresh_path, campaign, plan);
  on_root(communicator, [&] {
    if (how != StorePlan::extend) return;
    const Store old = Store::open_serial(store_path);
    const std::size_t copied = copy_runs(old, fresh, plan);
    spdlog::info("copied the {} runs of the old store; {} runs are new", copied,
                 plan.runs.size() - copied);
  });
  fresh.close();
  on_root(communicator, [&] {
    if (how == StorePlan::extend) keep_previous_version(store_path);
    std::filesystem::rename(fresh_path, store_path);  // atomic: the old or the new store
  });
  communicator.barrier();
}

// Pins every rank to the campaign's kernel path `path` (the store's, or rank 0's for a new
// store) by the rule of kernel_path_provenance.hpp. If any rank cannot run it, every rank
// throws OtherBuildStore with the reason of the lowest such rank (before the store is touched).
void run_on_campaign_kernel_path(const mpi::Communicator& communicator,
                                 const std::string& store_path, const std::string& path) {
  const KernelPathContinuation mine =
      continue_on_kernel_path(store_path, path, kernel::kernel_path_request(), kernel::this_cpu());
  int refusing = mine.refusal.empty() ? communicator.size() : communicator.rank();
  MPI_Allreduce(MPI_IN_PLACE, &refusing, 1, MPI_INT, MPI_MIN, communicator.get());
  if (refusing == communicator.size()) {
    if (!mine.path) return;
    if (communicator.is_root() && *mine.path != kernel::active_kernel_path())
      spdlog::info("continuing {} on its recorded kernel path {}", store_path, path);
    kernel::pin_kernel_path(*mine.path);
    return;
  }
  std::string reason = mine.refusal;
  int length = static_cast<int>(reason.size());
  MPI_Bcast(&length, 1, MPI_INT, refusing, communicator.get());
  reason.resize(static_cast<std::size_t>(length));
  MPI_Bcast(reason.data(), length, MPI_CHAR, refusing, communicator.get());
  if (refusing != 0) {
    reason = fmt::format("rank {} ({}): {}", refusing, mpi::processor_name(), reason);
  }
  throw OtherBuildStore(reason);
}

}  // namespace

CampaignRunResult run_campaign(const CampaignRunOptions& options, MPI_Comm world) {
  const mpi::Communicator communicator(world);
  const StopSignals stop_signals;

  std::string text;
  on_root(communicator, [&] {
    text = options.campaign_text.empty() ? read_text(options.campaign_path) : options.campaign_text;
  });
  communicator.broadcast(text);
  // Every rank parses the same text, so a bad campaign throws the same error everywhere.
  const Campaign campaign =
      parse_campaign(text, options.campaign_path, options.allow_unstable_time_step);
  const RunPlan plan = plan_runs(campaign);
  const std::string store_path = options.store_path.empty() ? campaign.store : options.store_path;
  const std::string checkpoints = checkpoint_directory(store_path);
  if (communicator.is_root()) {
    spdlog::info("campaign '{}': {} runs ({} relaxations, {} shear runs) into {} on {} rank(s)",
                 campaign.name, plan.runs.size(), plan.relaxation_count, plan.shear_count(),
                 store_path, communicator.size());
    if (const std::string spin = spin_warning_block(campaign); !spin.empty())
      spdlog::warn("{}", spin);
    if (communicator.size() > 1) {
      spdlog::info(
          "rank 0 schedules and mostly sleeps; {} worker rank(s) compute (mpirun -np "
          "C+1 keeps C cores busy)",
          communicator.size() - 1);
    }
  }

  std::optional<LockFile> lock;
  on_root(communicator, [&] { lock.emplace(LockFile::acquire(store_path + ".lock")); });

  int how = 0;
  std::string previous_commit;  // of the build that wrote the store, if it exists
  std::string kernel_path;      // the campaign's: the store's, or rank 0's for a new store
  on_root(communicator, [&] {
    how = static_cast<int>(decide(store_path, campaign, options, previous_commit, kernel_path));
    if (static_cast<StorePlan>(how) == StorePlan::create)
      kernel_path = kernel::kernel_path_name(kernel::active_kernel_path());
  });
  communicator.broadcast(how);
  communicator.broadcast(previous_commit);
  communicator.broadcast(kernel_path);
  run_on_campaign_kernel_path(communicator, store_path, kernel_path);
  if (communicator.is_root()) spdlog::info("{}", kernel::kernel_path_summary());
  on_root(communicator, [&] {
    const std::size_t workers = std::max(1, communicator.size() - 1);
    const SpaceNeeded needed =
        space_needed(plan, store_path, static_cast<StorePlan>(how) != StorePlan::resume, workers);
    if (const auto shortfall = space_shortfall(needed, store_path)) throw StorageFault(*shortfall);
  });
  if (static_cast<StorePlan>(how) != StorePlan::resume) {
    build_store(communicator, store_path, campaign, plan, static_cast<StorePlan>(how));
  }

  Store store = Store::open(communicator.get(), store_path);
  // A continuation by another build (forced) is on record in the store itself.
  if (static_cast<StorePlan>(how) != StorePlan::create && previous_commit != this_build_commit())
    record_continuation(communicator.get(), store.file(), previous_commit);
  FarmSettings settings{.checkpoint_directory = checkpoints,
                        .poll_interval = options.poll_interval,
                        .worker_timeout = options.worker_timeout,
                        .instruments = options.instruments,
                        .run_ended = options.run_ended};
  if (settings.worker_timeout.count() > 0)
    settings.heartbeat_interval =
        std::min(settings.heartbeat_interval, settings.worker_timeout / 4);
  FarmOutcome outcome = FarmOutcome::complete;
  std::string fault;  // rank 0: the resource fault that stopped the campaign
  if (communicator.is_root()) {
    spdlog::info("store {} (MPI-IO layer: {})", store_path, store.mpi_io_layer());
    try {
      Bookkeeper bookkeeper(store, plan, checkpoints);
      outcome = communicator.size() == 1
                    ? run_serially(store, plan, bookkeeper, *lock, settings)
                    : run_master(communicator.get(), bookkeeper, *lock, settings);
      fault = bookkeeper.resource_fault().value_or("");
    } catch (...) {
      if (communicator.size() == 1) throw;
      // The workers wait for the master's messages and then for the store's collective close:
      // only an abort ends the job now. The store is as after a kill -9: resumable.
      const WorkerFault error = current_fault(0);
      spdlog::error("master: {}; aborting the job (run it again to resume)", error.cause);
      mpi::Environment::abort(error.kind == FaultKind::resource ? resource_fault_abort_code
                                                                : internal_error_abort_code);
    }
    if (outcome == FarmOutcome::worker_lost) {
      // The silent worker can join no collective call: end the job, keeping what is stored.
      lock->release();
      spdlog::error(
          "campaign '{}' aborted: a worker stopped answering; every other running run is "
          "checkpointed in {}/; run the same command again to resume",
          campaign.name, checkpoints);
      mpi::Environment::abort(worker_lost_abort_code);
    }
  } else {
    run_worker(communicator.get(), store, plan, settings);
  }
  store.close();
  int outcome_code = static_cast<int>(outcome);
  communicator.broadcast(outcome_code);
  outcome = static_cast<FarmOutcome>(outcome_code);
  if (communicator.is_root()) {
    if (outcome == FarmOutcome::resource_fault) {
      spdlog::error(
          "campaign '{}' stopped by a resource fault: {}. Every other running run is "
          "checkpointed in {}/ where the storage took it; make room and run the same command "
          "again to resume",
          campaign.name, fault, checkpoints);
    } else if (outcome == FarmOutcome::interrupted) {
      spdlog::warn(
          "campaign '{}' interrupted: every running run is checkpointed in {}/; run "
          "the same command again to resume",
          campaign.name, checkpoints);
    } else {
      spdlog::info("campaign '{}' complete: store {}", campaign.name, store_path);
      remove_finished_checkpoints(checkpoints);
    }
    lock->release();
  }
  switch (outcome) {
    case FarmOutcome::complete:
      return CampaignRunResult::complete;
    case FarmOutcome::resource_fault:
      return CampaignRunResult::resource_fault;
    default:
      return CampaignRunResult::interrupted;
  }
}

}  // namespace orowan::engine
