#include "engine/campaign/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/campaign/cost_model.hpp"
#include "engine/store/recorded_series.hpp"

namespace orowan::engine {
namespace {

constexpr double real = sizeof(double);           // 8 B
constexpr double index32 = sizeof(std::int32_t);  // 4 B
constexpr double index64 = sizeof(std::int64_t);  // 8 B

// Per run of the plan, on every rank: the PlannedRun (scene, material, shear settings, steps;
// about 300 B) and its 16-character id on the heap.
constexpr double planned_run_bytes = 400.0;
// Per run on the master: its RunRecord (three strings, counters), the scheduler's queue entry
// and the provenance row it writes; about 300 B.
constexpr double master_run_bytes = 300.0;
// The master's HDF5 metadata cache and the store's open objects (HDF5's default cache holds at
// most 2 MB per file before it evicts).
constexpr double store_metadata_bytes = 4e6;

}  // namespace

double MemoryEstimate::total_bytes() const {
  double bytes = 0.0;
  for (const MemoryTerm& term : terms) bytes += term.bytes;
  return bytes;
}

double listed_pairs_per_particle(double alpha, double skin_fraction) {
  // Triangular lattice of spacing b = (1 - alpha) d: count the neighbours i a1 + j a2 of the
  // origin within the cutoff, in units of d.
  const double b = 1.0 - alpha, cutoff = 1.0 + skin_fraction;
  const int reach = static_cast<int>(std::ceil(cutoff / (b * std::sqrt(3.0) / 2.0))) + 1;
  int neighbours = 0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      if (i == 0 && j == 0) continue;
      const double x = b * (i + 0.5 * j), y = b * (std::sqrt(3.0) / 2.0) * j;
      if (x * x + y * y < cutoff * cutoff) ++neighbours;
    }
  }
  return 0.5 * neighbours;  // half list: every pair once
}

MemoryEstimate worker_memory(const PlannedRun& run, std::size_t planned_runs) {
  const double particles = static_cast<double>(particle_count(run.scene.shape, run.scene.material));
  const double pairs =
      particles * listed_pairs_per_particle(run.scene.shape.alpha, run.scene.skin_fraction);
  const double walls = 2.0 * run.scene.shape.cells_x + 1.0;
  const bool frictional = is_frictional(run);
  const bool shear = run.kind == RunKind::shear;

  // The pair list proper: first, second (int32), periodic shift and virial weight (double),
  // run order (int64); per particle the group starts (int32) and the positions at the build.
  const double list_pair_bytes = 2 * index32 + 2 * real + index64;
  const double list_particle_bytes = index32 + 2 * real;
  // The build's scratch, kept between builds: per pair the found pairs (two int32 and a
  // double) and the run of each pair (size_t); per particle the cell order, members and fill
  // (int32), positions in cell order (double) and the wall flag (byte); at most one cell
  // per particle (cell start).
  const double scratch_pair_bytes = 2 * index32 + real + index64;
  const double scratch_particle_bytes = 4 * index32 + 2 * real + 1;
  const double one_list = pairs * (list_pair_bytes + scratch_pair_bytes) +
                          particles * (list_particle_bytes + scratch_particle_bytes);

  MemoryEstimate estimate;
  estimate.terms.push_back({"process", process_bytes});
  estimate.terms.push_back({"plan", planned_runs * planned_run_bytes});
  // Position, velocity, spin, force and torque: 8 doubles per particle; the top wall's start
  // and image shift per wall particle; contact counts and the dislocation finder's union-find
  // (int32 each, three arrays).
  estimate.terms.push_back({"particles", particles * (8 * real + 3 * index32) + walls * 2 * real});
  // With friction the list before the last rebuild is kept too (to carry the history over).
  estimate.terms.push_back({"neighbour lists", (frictional ? 2.0 : 1.0) * one_list});
  // Pass 1's per-pair force and torque, and on recording steps separation and overlap (the
  // arrays stay allocated): 6 doubles per pair.
  estimate.terms.push_back({"pair forces", pairs * 6 * real});
  if (frictional) {
    // The history h in run order and in list order (2 doubles each per pair), and the new
    // arrays a rebuild carries it into.
    estimate.terms.push_back({"tangential history", pairs * 6 * real});
  }
  if (shear) {
    // The recorded series, every observable per record, in memory until the run ends; a
    // vector grows by doubling, so up to twice that is reserved: count 1.5 times.
    const double records =
        static_cast<double>(run.steps) / static_cast<double>(run.record_interval);
    estimate.terms.push_back({"recorded series", 1.5 * records * observable_count * real});
  }
  // A checkpoint is written from a copy of the state (kernel::Checkpoint): the 8 particle
  // arrays, the list's positions at build, shifts and weights, its indices widened to int64,
  // the history, and a copy of the series; a shear run starts by reading its relaxation's
  // state, the same size. Also the final particle state handed to the store (5 doubles and an
  // int64 per particle), which never coexists with a checkpoint copy: the larger counts.
  const double checkpoint_bytes = particles * (8 * real + 2 * real + index64) +
                                  pairs * (2 * real + 2 * index64) +
                                  (frictional ? pairs * 2 * real : 0.0);
  estimate.terms.push_back({"checkpoint copy", std::max(checkpoint_bytes, particles * 6 * real)});
  return estimate;
}

std::size_t most_demanding_run(const RunPlan& plan) {
  std::size_t most = 0;
  double bytes = -1.0;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const double run_bytes = worker_memory(plan.runs[i], plan.runs.size()).total_bytes();
    if (run_bytes > bytes) {
      bytes = run_bytes;
      most = i;
    }
  }
  return most;
}

MemoryEstimate master_memory(const RunPlan& plan) {
  const double runs = static_cast<double>(plan.runs.size());
  MemoryEstimate estimate;
  estimate.terms.push_back({"process", process_bytes});
  estimate.terms.push_back({"plan", runs * planned_run_bytes});
  estimate.terms.push_back({"run table", runs * master_run_bytes});
  estimate.terms.push_back({"store metadata", store_metadata_bytes});
  return estimate;
}

MemoryEstimate serial_memory(const RunPlan& plan) {
  MemoryEstimate estimate = worker_memory(plan.runs[most_demanding_run(plan)], plan.runs.size());
  for (const MemoryTerm& term : master_memory(plan).terms)
    if (term.name != "process" && term.name != "plan") estimate.terms.push_back(term);
  return estimate;
}

}  // namespace orowan::engine
