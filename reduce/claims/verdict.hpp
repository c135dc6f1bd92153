#pragma once
// The verdict on a claim, by its rule (claim.hpp):
//   holds     the measurement meets the study's value within the tolerance (value: within k
//             errors or within the relative tolerance, either; range: inside [low, high],
//             widened by k errors of the measurement and by the relative tolerance; below /
//             above: on the right side, with the same allowances; better_than_baselines: Q of
//             the variable below every baseline's);
//   differs   it does not: by how much, in errors and in percent;
//   untested  the selection does not meet the claim's requirements, or the statistic cannot be
//             determined on it (the reason says which), or the rule is in errors and the
//             measurement has none.

#include <string>

#include "reduce/claims/claim.hpp"
#include "reduce/claims/measurement.hpp"

namespace orowan::reduce::claims {

enum class VerdictKind { holds, differs, untested };

struct Verdict {
  VerdictKind kind = VerdictKind::untested;
  std::string reason;
  double deviation_errors = std::numeric_limits<double>::quiet_NaN();  // (measured - study)/error
  double deviation_percent =
      std::numeric_limits<double>::quiet_NaN();  // 100 (measured - study)/study
};

const char* verdict_name(VerdictKind kind);

Verdict judge(const Expectation& study, const Measurement& measurement);

}  // namespace orowan::reduce::claims
