#pragma once
// `status --where KEY=VALUE[,VALUE...]`: selecting runs by their parameters.
//
// KEY is a name of the campaign file: N_x, N_y, alpha, shear_rate, friction, restitution, or
// kind (relaxation, shear), or an alias (rate, mu_p, e: app/parameter_names.hpp). Several values of
// one filter select a run that has any of them; several filters select a run that passes all of
// them. Numbers compare to a relative 1e-9, so 1e-4 and 0.0001 are the same friction. A relaxation
// has no shear rate and no friction (the store holds 0 for them), so a filter on shear_rate or
// friction selects shear runs only.

#include <string>
#include <vector>

#include "app/store_runs.hpp"

namespace orowan::app {

struct RunFilter {
  std::string key;
  std::vector<double> values;  // kind: 0 relaxation, 1 shear
  std::string text;            // as given, for messages
};

// The keys a filter accepts, for help texts: "N_x, N_y, alpha, ...".
std::string filter_keys();

// Parses "KEY=VALUE[,VALUE...]"; throws std::invalid_argument naming what is wrong and what is
// expected.
RunFilter parse_run_filter(const std::string& text);

bool passes(const RunFilter& filter, const StoreRuns& runs, std::size_t row);

// Rows of `runs` that pass every filter, in row order.
std::vector<std::size_t> select_runs(const StoreRuns& runs, const std::vector<RunFilter>& filters);

// The distinct values the store holds for the filter's key, e.g. "0.03, 0.05" (for the
// message when a filter selects nothing).
std::string values_in_store(const StoreRuns& runs, const std::string& key);

}  // namespace orowan::app
