#pragma once
// Evaluating a claim's statistic (claim.hpp lists them) on the runs of the given tables.

#include <vector>

#include "reduce/claims/claim.hpp"
#include "reduce/claims/measurement.hpp"
#include "reduce/claims/run_table.hpp"

namespace orowan::reduce::claims {

// Never throws for what the data lacks (too few runs, a missing cell): the measurement is then
// not determined and says why. Throws std::invalid_argument for a column no table has.
Measurement evaluate_statistic(const Claim& claim, const std::vector<NamedTable>& tables);

// Whether the selected runs meet the claim's requirements; the reason if not
// ("1 size, (100,40): the claim needs >= 2").
std::optional<std::string> unmet_requirement(const Claim& claim,
                                             const std::vector<NamedTable>& tables);

}  // namespace orowan::reduce::claims
