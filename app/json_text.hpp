#pragma once
// Writing JSON by hand for the few machine-readable outputs of the command line (status --json):
// strings escaped per RFC 8259, numbers that JSON cannot hold (NaN, inf) written as null.

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <string_view>

namespace orowan::app {

inline std::string json_string(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\t':
        quoted += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          quoted += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
        else
          quoted += c;
    }
  }
  return quoted + "\"";
}

inline std::string json_number(double value) {
  return std::isfinite(value) ? fmt::format("{:.17g}", value) : "null";
}

}  // namespace orowan::app
