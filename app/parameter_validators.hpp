#pragma once
// Command-line validators made from the kernel's parameter table (kernel/parameter_ranges.hpp),
// so that an option accepts exactly what a campaign file accepts.

#include <CLI/CLI.hpp>
#include <string>

#include "kernel/parameter_ranges.hpp"

namespace orowan::app {

// Accepts a number inside `range`; otherwise CLI11 reports "<option>: <value>: must be ...".
inline CLI::Validator in_range(const kernel::ParameterRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value)) return text + ": not a number";
        if (range.contains(value)) return {};
        return text + ": " + range.expectation();
      },
      range.interval());
}

}  // namespace orowan::app
