// `orowan run CAMPAIGN`: the campaign over MPI into its store (engine/farm/campaign_runner.hpp).
//
//   mpirun -np C+1 orowan run campaigns/demo.yaml    C workers + an idle master on C cores
//   orowan run campaigns/tiny.yaml                    without mpirun: the same, serially
//
// Exit codes (commands.hpp): 0 complete (failed runs are marked failed in the store), 2 bad
// campaign or a store of another campaign, 3 interrupted by SIGTERM/SIGINT/SIGUSR1 after every
// running run was checkpointed (run the same command again to resume), 4 the store is in use,
// 5 a resource fault (disk full, quota, read-only, I/O error) stopped it, 6 a worker stopped
// answering and the job was aborted.

#include <chrono>
#include <memory>

#include "app/campaign_job.hpp"
#include "app/commands.hpp"

namespace orowan::app {

void add_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<engine::CampaignRunOptions>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Run a campaign into its HDF5 store (under mpirun: rank 0 schedules, the others compute; "
      "-np C+1 keeps C cores busy). Running it again resumes. Exit codes: 0 complete, 1 internal "
      "error, 2 bad input, 3 interrupted (run again to resume), 4 store in use, 5 resource fault "
      "(disk full, quota, read-only: make room, run again), 6 a worker stopped answering (job "
      "aborted, run again)");
  command->add_option("campaign", options->campaign_path, "campaign YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--store", options->store_path,
                      "store file to use instead of the campaign's `store`");
  command->add_flag("--allow_unstable_time_step,--allow-unstable-time-step",
                    options->allow_unstable_time_step,
                    "accept a time step above the stability bound (the blow-up detector still "
                    "watches every run and marks a run that blows up as failed)");
  command->add_flag("--allow_other_build,--allow-other-build", options->allow_other_build,
                    "resume or extend a store written by another build of orowan (refused by "
                    "default: its runs would not continue bit for bit); recorded in "
                    "/provenance/continued_by");
  command->add_flag("--profile", options->instruments.phase_timers,
                    "time the phases of the step (kick and drift, wall, neighbours, forces, "
                    "energy balance, measure) of every run; the seconds go into the store's "
                    "/provenance/runs/seconds_<phase> columns");
  auto timeout_seconds = std::make_shared<double>(120.0);
  command
      ->add_option("--worker-timeout", *timeout_seconds,
                   "seconds a worker computing a run may stay silent (it sends a heartbeat "
                   "while it steps) before the job checkpoints the others and aborts with exit "
                   "code 6; 0: wait for ever")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->callback([options, timeout_seconds, &exit_code] {
    options->worker_timeout = std::chrono::milliseconds(static_cast<long>(*timeout_seconds * 1e3));
    exit_code = run_campaign_job(*options);
  });
}

}  // namespace orowan::app
