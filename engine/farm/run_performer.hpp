#pragma once
// A worker's whole job for one run: execute it, store its results in its own rows of the
// store (series and final configuration, or relaxed state), drop its checkpoint, and report.
// Used by the MPI workers and by the serial (one-rank) campaign alike.

#include <cstddef>
#include <string>

#include "engine/campaign/run_plan.hpp"
#include "engine/farm/run_executor.hpp"
#include "engine/farm/run_report.hpp"
#include "engine/store/store.hpp"

namespace orowan::engine {

RunReport perform_run(const Store& store, const RunPlan& plan, std::size_t run,
                      const std::string& checkpoint_directory, const RunHooks& hooks, int rank);

}  // namespace orowan::engine
