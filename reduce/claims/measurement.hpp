#pragma once
// What a claim's statistic gives on the selected runs (statistic.hpp computes it).

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orowan::reduce::claims {

struct Measurement {
  bool determined = false;
  std::string reason;  // why not determined: "3 points for a 2-parameter fit: no error"
  double value = std::numeric_limits<double>::quiet_NaN();
  double error = std::numeric_limits<double>::quiet_NaN();  // NaN: none
  std::optional<std::pair<double, double>> interval;        // range, threshold, paired range
  std::vector<std::pair<std::string, double>> baselines;    // collapse: Q of each baseline
  std::size_t rows = 0;
  std::string details;  // what was computed on what: "linear fit over 3 runs (weighted)"

  // "8.1e-4 ± 2.0e-5", "0.31 ... 0.44", "Q 0.19"
  std::string text() const;
};

// A number with 4 significant digits, and an error with 2.
std::string format_value(double value);
std::string format_error(double error);

}  // namespace orowan::reduce::claims
