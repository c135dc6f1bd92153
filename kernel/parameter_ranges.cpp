#include "kernel/parameter_ranges.hpp"

#include <fmt/format.h>

#include <cmath>

namespace orowan::kernel {

bool ParameterRange::contains(double value) const {
  if (std::isnan(value)) return false;
  const bool above = lower_closed ? value >= lower : value > lower;
  const bool below = upper_closed ? value <= upper : value < upper;
  return above && below;
}

std::string ParameterRange::interval() const {
  const bool bounded_above = std::isfinite(upper);
  if (!bounded_above) return fmt::format("{} {}", lower_closed ? ">=" : ">", lower);
  return fmt::format("in {}{}, {}{}", lower_closed ? '[' : '(', lower, upper,
                     upper_closed ? ']' : ')');
}

std::string ParameterRange::expectation() const {
  return unit.empty() ? "must be " + interval() : fmt::format("must be {} [{}]", interval(), unit);
}

}  // namespace orowan::kernel
