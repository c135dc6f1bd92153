#pragma once
// Synthetic stores for the reducer's tests: a real campaign and plan written through the
// engine's Store (so the schema is the engine's), whose shear runs are marked done with series
// the test constructs instead of simulating. Needs MPI initialised (one rank is enough).

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "engine/campaign/run_plan.hpp"
#include "engine/store/recorded_series.hpp"

namespace orowan::reduce::testing {

// Index of an observable in engine::RecordedSeries::columns.
std::size_t observable_index(std::string_view name);

// A series whose every observable is 0 but `strain` (shear_rate dt step) and `step`.
engine::RecordedSeries zero_series(const engine::PlannedRun& run, std::size_t records);

using SeriesMaker =
    std::function<engine::RecordedSeries(const engine::PlannedRun& run, std::size_t shear_index)>;

struct SyntheticStore {
  std::string yaml;    // the campaign (validated by engine::parse_campaign)
  SeriesMaker series;  // the recorded series of each shear run (any length <= records)
  std::set<std::size_t> failed_shear_runs;  // marked failed instead of done
  bool final_states = true;  // frozen bicrystal with its contact numbers as final configuration
  bool relaxed_states = true;
};

// Writes the store at `path` (replacing a file there) and returns the plan it holds.
engine::RunPlan write_synthetic_store(const std::string& path, const SyntheticStore& store);

}  // namespace orowan::reduce::testing
