#pragma once
// The run table of a store as `status` reads it: parameters, state and provenance of every run,
// one vector element per row of /results/runs.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/store/run_table.hpp"
#include "engine/store/store.hpp"
#include "store/store_layout.hpp"

namespace orowan::app {

struct StoreRuns {
  std::vector<std::string> ids;
  std::vector<engine::RunRecord> records;
  std::vector<engine::ProvenanceRecord> provenance;
  std::vector<std::int8_t> kind;  // store_layout::RunKind codes
  std::vector<std::int64_t> cells_x, rows, particles, steps;
  std::vector<double> alpha, restitution, shear_rate, friction;
  std::vector<double> estimated_core_seconds;  // the cost model's estimate of each run [s]
  bool adaptive = false;                       // shear runs may stop before their planned steps

  std::size_t size() const { return records.size(); }
  bool shear(std::size_t row) const {
    return kind[row] == static_cast<std::int8_t>(store_layout::RunKind::shear);
  }
  // Whether the run has ended (done or failed): its provenance row is written.
  bool ended(std::size_t row) const;
  // particle_count x planned steps.
  double planned_particle_steps(std::size_t row) const;
  // particle_count x the steps still to compute (0 once ended).
  double remaining_particle_steps(std::size_t row) const;
};

StoreRuns read_store_runs(const engine::Store& store);

}  // namespace orowan::app
