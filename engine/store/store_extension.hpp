#pragma once
// Extending a store: a campaign file that adds grid values to the store's campaign gets a new
// store file, created for the whole new plan, into which every run of the old store is copied
// by run id (its state, provenance, series and particle states). The old file is kept as
// `<store>.previous` until the next extension. Datasets are sized once, at creation, so
// this copy is what lets a store grow without resizing datasets while ranks write them.

#include "engine/campaign/run_plan.hpp"
#include "engine/store/store.hpp"

namespace orowan::engine {

// Copies every run of `from` that `to_plan` (the plan `to` was created for) also holds.
// Called by one rank (independent writes into `to`). Returns the number of runs copied.
std::size_t copy_runs(const Store& from, const Store& to, const RunPlan& to_plan);

}  // namespace orowan::engine
