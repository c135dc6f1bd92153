#include "reduce/claims/measurement.hpp"

#include <fmt/format.h>

namespace orowan::reduce::claims {

std::string format_value(double value) {
  if (std::isnan(value)) return "nan";
  return fmt::format("{:.4g}", value);
}

std::string format_error(double error) {
  return fmt::format("{:.2g}", error);
}

std::string Measurement::text() const {
  if (!determined) return "-";
  if (interval) return format_value(interval->first) + " ... " + format_value(interval->second);
  if (std::isfinite(error)) return format_value(value) + " ± " + format_error(error);
  return format_value(value);
}

}  // namespace orowan::reduce::claims
