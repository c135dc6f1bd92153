#pragma once
// Which runs a claim is about: filters on the reduced table's columns by the campaign file's
// names (alpha, shear_rate, friction, restitution, N_x, N_y, sizes), by the validity verdict and
// the measured regime, and by table.
//
//   select:
//     tables: [slice, sizes]        # labels of the tables given (default: all of them)
//     alpha: 0.05                   # a value, or a list of values
//     shear_rate: {min: 0.01, max: 0.1}   # or a closed range
//     sizes: [[400, 40]]            # (N_x, N_y) pairs
//     valid: true                   # numerically_valid = 1 (false: = 0; leave out: both)
//     window: 0.2                   # the reduction's window (--window)
//     regime: single                # measured_single_dislocation = 1; `proxy`: the study's
//                                   # N(6-Z) alpha^{3/2} <= 0.5 (single_dislocation = 1); `any`
//     lowest_rates: 2               # then keep the runs at the 2 lowest shear rates left

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "reduce/claims/run_table.hpp"

namespace orowan::reduce::claims {

struct ColumnFilter {
  std::string column;
  std::vector<double> values;              // any of these (relative tolerance 1e-9)
  std::optional<double> minimum, maximum;  // or within [minimum, maximum]
};

enum class RegimeFilter { any, measured_single, proxy_single };

struct Selection {
  std::vector<std::string> tables;  // empty: every table
  std::vector<ColumnFilter> filters;
  std::vector<std::array<long, 2>> sizes;  // empty: every size
  std::optional<bool> valid;
  RegimeFilter regime = RegimeFilter::any;
  std::optional<int> lowest_rates;

  // Human-readable, for the report: "alpha 0.05, friction 0, valid, one dislocation".
  std::string description() const;
};

// `base` narrowed by `extra` (a ratio's numerator, a paired statistic's reference runs): a
// filter of `extra` on a column replaces `base`'s on that column; the rest of both applies.
Selection narrowed(const Selection& base, const Selection& extra);

// The rows of `tables` that `selection` keeps, in table order then row order.
std::vector<const RunRow*> select_rows(const std::vector<NamedTable>& tables,
                                       const Selection& selection);

// Whether two numbers of the table are the same grid value.
bool same_value(double a, double b);

}  // namespace orowan::reduce::claims
