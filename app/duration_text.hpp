#pragma once
// A duration for people: seconds, minutes, hours or days, whichever reads best.

#include <fmt/format.h>

#include <string>

namespace orowan::app {

inline std::string duration_text(double seconds) {
  if (seconds < 120.0) return fmt::format("{:.1f} s", seconds);
  if (seconds < 2.0 * 3600.0) return fmt::format("{:.1f} min", seconds / 60.0);
  if (seconds < 3.0 * 86400.0) return fmt::format("{:.1f} h", seconds / 3600.0);
  return fmt::format("{:.1f} days", seconds / 86400.0);
}

}  // namespace orowan::app
