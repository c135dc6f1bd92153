#pragma once
// What a worker tells the master about a run it held.

#include <cstddef>
#include <cstdint>

#include "engine/store/run_table.hpp"

namespace orowan::engine {

enum class RunOutcome : std::int8_t {
  completed = 0,   // all its steps, results stored
  failed = 1,      // the blow-up detector fired; results up to the failure stored
  interrupted = 2  // stopped by a signal after a checkpoint; resumes from it
};

struct RunReport {
  std::size_t run = 0;  // row in the plan and the store
  RunOutcome outcome = RunOutcome::completed;
  RunRecord record;             // the run's new state columns
  ProvenanceRecord provenance;  // completed and failed runs
};

}  // namespace orowan::engine
