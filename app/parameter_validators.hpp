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

// Adds `validator` to `option` and shows the two in --help as one readable type,
// "FLOAT in (0, 0.5)" (CLI11 alone prints the validator after a colon, "FLOAT:in (0, 0.5)").
inline CLI::Option* check_shown(CLI::Option* option, CLI::Validator validator) {
  const std::string shown = option->get_type_name() + " " + validator.get_description();
  return option->check(validator.description(""))->type_name(shown);
}

// A number in [low, high], shown as "FLOAT in [0.01, 1]" (CLI::Range shows "FLOAT in [0.01 - 1]").
inline CLI::Validator in_closed_interval(double low, double high) {
  return CLI::Validator(
      [low, high](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value)) return text + ": not a number";
        if (value >= low && value <= high) return {};
        return text + ": must be in [" + CLI::detail::to_string(low) + ", " +
               CLI::detail::to_string(high) + "]";
      },
      "in [" + CLI::detail::to_string(low) + ", " + CLI::detail::to_string(high) + "]");
}

}  // namespace orowan::app
