#pragma once
// What one MPI rank of a campaign holds in memory, estimated from the plan before any run.
//
// A worker holds one run at a time, so its peak is that of the plan's most demanding run: the
// kernel's arrays (kernel/particles.hpp, neighbor_list.hpp, pair_loop.hpp,
// tangential_history.hpp), the recorded series of a shear run (engine/store/
// recorded_series.hpp), the copy of the state a checkpoint is written from, and the process
// itself (code, MPI, HDF5). The master holds the plan and the run table of every run. Each
// term is an estimate of the bytes in use, not of the allocator's capacity; checked against
// the maximum resident set size of `orowan run` (tests/cli/memory_estimate_test.sh).

#include <cstddef>
#include <string>
#include <vector>

#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {

struct MemoryTerm {
  std::string name;  // e.g. "neighbour lists"
  double bytes = 0.0;
};

struct MemoryEstimate {
  std::vector<MemoryTerm> terms;
  double total_bytes() const;
};

// The resident size of an `orowan run` process before it allocates for any run: code, the C++,
// MPI and HDF5 libraries and their buffers [bytes]. Measured (max RSS of `orowan run
// campaigns/tiny.yaml`, serial, whose runs of ~200 particles add < 1 MB).
inline constexpr double process_bytes = 30e6;

// Pairs per particle in the half neighbour list of the crystal at overlap `alpha`: half the
// lattice neighbours closer than the cutoff (1 + skin_fraction) d (3 at the default skin).
double listed_pairs_per_particle(double alpha, double skin_fraction);

// A worker computing `run` (plus the plan every rank holds).
MemoryEstimate worker_memory(const PlannedRun& run, std::size_t planned_runs);

// The run of `plan` whose worker needs the most memory (index into plan.runs).
std::size_t most_demanding_run(const RunPlan& plan);

// The master (rank 0): the plan, the run table and its bookkeeping, the store's metadata.
MemoryEstimate master_memory(const RunPlan& plan);

// `orowan run` without mpirun: one process is the master and a worker at the most demanding
// run (the process and the plan counted once).
MemoryEstimate serial_memory(const RunPlan& plan);

}  // namespace orowan::engine
