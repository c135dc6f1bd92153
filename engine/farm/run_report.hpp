#pragma once
// What a worker tells the master about a run it held.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "engine/store/run_table.hpp"
#include "kernel/energy_balance.hpp"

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
  // Shear runs with RunInstruments::energy_balance. Not sent over MPI: only the serial farm
  // (`orowan simulate`, one-rank `orowan run`) hands it on.
  std::optional<kernel::EnergyBalance> energy_balance;
};

}  // namespace orowan::engine
