#pragma once
// Each subcommand of `orowan` lives in its own file app/<name>_command.cpp and registers
// itself here. A command's callback stores its process exit code in `exit_code`:
//   0  done (a campaign is complete; failed runs are marked failed in the store)
//   1  internal error
//   2  bad input (the message names the file, key or line and what is expected)
//   3  interrupted by SIGTERM/SIGINT/SIGUSR1 after checkpointing: run again to resume
//   4  the store is in use by another `orowan run` (lock file held by a live process)

#include <CLI/CLI.hpp>

namespace orowan::app {

enum ExitCode : int {
  done = 0,
  internal_error = 1,
  bad_input = 2,
  interrupted = 3,
  store_busy = 4
};

void add_simulate_command(CLI::App& app, int& exit_code);  // one run of the kernel
void add_plan_command(CLI::App& app, int& exit_code);      // runs and cost of a campaign
void add_run_command(CLI::App& app, int& exit_code);       // a campaign over MPI into a store
void add_status_command(CLI::App& app, int& exit_code);    // progress of a store
void add_reduce_command(CLI::App& app, int& exit_code);    // steady values, fits, figures
void add_export_command(CLI::App& app, int& exit_code);    // a particle state for viewers
void add_claims_command(CLI::App& app, int& exit_code);    // a study's claims on tables

}  // namespace orowan::app
