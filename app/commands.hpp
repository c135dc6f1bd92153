#pragma once
// Each subcommand of `orowan` lives in its own file app/<name>_command.cpp and registers
// itself here. A command's callback stores its process exit code in `exit_code`:
//   0  done (a campaign is complete; failed runs are marked failed in the store)
//   1  internal error
//   2  bad input (the message names the file, key or line and what is expected)
//   3  interrupted by SIGTERM/SIGINT/SIGUSR1 after checkpointing: run again to resume
//   4  the store is in use by another `orowan run` (lock file held by a live process)
//   5  resource fault: the storage refused a write (disk full, quota, read-only, I/O error) or
//      memory ran out, or too little space to start; the message says what, how much was
//      needed and free; every other run checkpointed where it could: make room, run again
//   6  a worker stopped answering (SIGSTOP, hung, node lost) for --worker-timeout: the others
//      checkpointed and the job was aborted; run again to resume

#include <CLI/CLI.hpp>

namespace orowan::app {

enum ExitCode : int {
  done = 0,
  internal_error = 1,
  bad_input = 2,
  interrupted = 3,
  store_busy = 4,
  resource_fault = 5,
  worker_lost = 6
};

void add_simulate_command(CLI::App& app, int& exit_code);  // one run of the kernel
void add_plan_command(CLI::App& app, int& exit_code);      // runs and cost of a campaign
void add_run_command(CLI::App& app, int& exit_code);       // a campaign over MPI into a store
void add_status_command(CLI::App& app, int& exit_code);    // progress of a store
void add_reduce_command(CLI::App& app, int& exit_code);    // steady values, fits, figures
void add_export_command(CLI::App& app, int& exit_code);    // a particle state for viewers
void add_claims_command(CLI::App& app, int& exit_code);    // a study's claims on tables

}  // namespace orowan::app
