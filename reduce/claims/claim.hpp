#pragma once
// One claim of a study, as a claims file states it (docs/reduce.md, "Claims"): which runs, what
// statistic of them, what the study says it is, and the rule that turns the two into a verdict.
//
// Statistics (`statistic.kind`):
//   value      `of` at the one run the selection leaves; error from the column `<of>_error`
//   ratio      `of` at the `numerator` run over `of` at the `denominator` run (each a selection
//              on top of the claim's), errors propagated in quadrature of relative errors
//   range      min ... max of `of` over the selected runs
//   fit        `model: linear` (y = intercept + slope x), `power` (y = prefactor x^exponent,
//              linear in logs) or `empirical` (the study's law, reduce/empirical_fit.hpp); one
//              `parameter` is the claim's value, with its least-squares error. Unweighted by
//              default: every run counts alike and the error comes from the scatter about the
//              line, because the runs' block-averaged errors (down to 1e-6 of mu_b at fast
//              rates) are far below the departures of real data from these laws, so weights
//              would let one precise run fix the line; `weighted: true` weights by 1/error^2.
//   collapse   the collapse measure Q (reduce/collapse.hpp) of `variable` and of each of the
//              `baselines` on the same runs, grouped by `group_by`
//   paired     each selected run against the run of the `against` selection (on top of the
//              claim's) that matches it on `match` (default: id), e.g. the same run reduced with
//              another window, or the same cell at another time step: relative differences of
//              `of` (run - reference) / reference, summarised as the largest |.|
//              (`summary: max_abs`) or their min ... max (`summary: range`)
//   threshold  the interval of `of` that separates the runs with `class` = 1 from those with 0:
//              (max over class 1, min over class 0)
// Verdict rules (`study`): `value` with `tolerance` (`errors: k`, `relative: r`; holds if either
// is met; default 2 errors), `range: [low, high]`, `below`/`above`, `inside: v` (v lies in the
// measured interval, e.g. a threshold), `better_than_baselines`, or `within_claim: id` (the
// measured range lies in that of an earlier claim, e.g. a bias at low rates against the bias
// measured at high rates).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reduce/claims/expression.hpp"
#include "reduce/claims/selection.hpp"

namespace orowan::reduce::claims {

enum class StatisticKind { value, ratio, range, fit, collapse, paired, threshold };
enum class FitModel { linear, power, empirical };

struct StatisticSpec {
  StatisticKind kind = StatisticKind::value;
  Expression of;                                    // value, ratio, range, paired, threshold
  std::optional<Selection> numerator, denominator;  // ratio
  FitModel model = FitModel::linear;                // fit
  Expression x, y;                                  // fit
  std::string parameter;                            // fit
  bool weighted = false;                            // fit: by 1/error^2 of y (when all known)
  Expression variable;                              // collapse
  std::vector<Expression> baselines;                // collapse
  std::vector<std::string> group_by;                // collapse
  int degree = 3;                                   // collapse
  std::optional<Selection> against;                 // paired: the reference runs
  std::vector<std::string> match;                   // paired
  bool summary_range = false;                       // paired
  std::string class_column;                         // threshold
};

enum class ExpectationKind {
  value,
  range,
  below,
  above,
  inside,
  better_than_baselines,
  within_claim
};

struct Expectation {
  ExpectationKind kind = ExpectationKind::value;
  double value = 0.0, low = 0.0, high = 0.0;
  std::optional<double> tolerance_errors, tolerance_relative;
  std::string text;   // the study's value as the report shows it
  std::string claim;  // within_claim: the earlier claim whose measured range is the reference
};

// What the selection must hold for the claim to be tested at all, e.g. a size claim needs
// runs of at least two sizes: `requires: {distinct: {size: 2}}`.
struct Requirements {
  std::vector<std::pair<std::string, int>> distinct;  // column (or `size`), count
  int rows = 0;
};

struct Claim {
  std::string id;
  std::string statement;  // the study's words
  std::string location;   // file:line of the claim, for messages
  Selection selection;
  StatisticSpec statistic;
  Expectation study;
  Requirements requirements;
};

}  // namespace orowan::reduce::claims
