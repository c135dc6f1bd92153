#pragma once
// Evaluating a claims file on tables, and writing the verdicts as a Markdown table (with the
// details of each claim below it), CSV (RFC 4180) and JSON.

#include <ostream>
#include <vector>

#include "reduce/claims/claim.hpp"
#include "reduce/claims/measurement.hpp"
#include "reduce/claims/run_table.hpp"
#include "reduce/claims/verdict.hpp"

namespace orowan::reduce::claims {

struct ClaimResult {
  const Claim* claim = nullptr;
  Measurement measurement;
  Verdict verdict;
  std::string study_text;  // the study's value, a referred claim's range resolved
};

std::vector<ClaimResult> evaluate_claims(const std::vector<Claim>& claims,
                                         const std::vector<NamedTable>& tables);

void write_markdown(std::ostream& out, const std::vector<ClaimResult>& results);
void write_csv(std::ostream& out, const std::vector<ClaimResult>& results);
void write_json(std::ostream& out, const std::vector<ClaimResult>& results);

}  // namespace orowan::reduce::claims
