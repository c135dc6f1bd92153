#pragma once
// Runs a job with the LAMMPS executable `lmp` (serial) in a fresh temporary directory:
// writes data.lammps and in.lammps, runs `lmp -in in.lammps -log log.lammps -screen none`
// there, reads back the snapshots, the observables and the timing, and removes the directory.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lammps_job.hpp"
#include "lammps_loop_time.hpp"
#include "lammps_output.hpp"

namespace orowan::reference {

struct LammpsResult {
  std::vector<LammpsSnapshot> snapshots;       // in the order of job.snapshot_steps
  std::vector<LammpsObservables> observables;  // every job.observable_interval steps
  LoopTime loop_time;                          // of the run
  std::string log;                             // the whole log.lammps
};

// `lmp` found on PATH, if any.
std::optional<std::filesystem::path> find_lammps_executable();

// Throws std::runtime_error if `lmp` is missing or fails (with the ERROR lines of its log).
// With `keep_directory` set, the working directory is kept and its path logged (debugging).
LammpsResult run_lammps(const LammpsJob& job, bool keep_directory = false);

}  // namespace orowan::reference
