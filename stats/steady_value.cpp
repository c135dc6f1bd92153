#include "steady_value.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace orowan::stats {

namespace {

SteadyValue from_blocks(const BlockAverage& blocks) {
  return {blocks.mean, blocks.standard_error, blocks.block_size, blocks.reliable};
}

}  // namespace

std::size_t steady_window_begin(std::size_t length, double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw std::invalid_argument("steady window fraction = " + std::to_string(fraction) +
                                ": must be in (0, 1]");
  const auto window =
      static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(length) - 1e-9));
  const std::size_t kept = std::min(length, std::max<std::size_t>(window, 2));
  return length - kept;
}

SteadyValue steady_value(std::span<const double> series, double fraction) {
  return from_blocks(block_average(series.subspan(steady_window_begin(series.size(), fraction))));
}

SteadyValue steady_ratio(std::span<const double> numerator, std::span<const double> denominator,
                         double fraction) {
  if (numerator.size() != denominator.size())
    throw std::invalid_argument("steady_ratio: series of different lengths");
  const std::size_t begin = steady_window_begin(numerator.size(), fraction);
  const BlockAverage top = block_average(numerator.subspan(begin));
  const BlockAverage bottom = block_average(denominator.subspan(begin));
  const double ratio = top.mean / bottom.mean;
  std::vector<double> linearised(numerator.size() - begin);
  for (std::size_t t = 0; t < linearised.size(); ++t)
    linearised[t] = (numerator[begin + t] - ratio * denominator[begin + t]) / bottom.mean;
  SteadyValue value = from_blocks(block_average(linearised));
  value.mean = ratio;
  return value;
}

}  // namespace orowan::stats
