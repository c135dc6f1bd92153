#pragma once
// A small valid campaign as text, line by line, so that a test can break one line and know
// where the error must point.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/campaign/campaign.hpp"

namespace orowan::engine::testing {

inline const char* const test_file = "test.yaml";

inline std::vector<std::string> valid_lines() {
  return {
      "name: test",                   // 1
      "store: test.h5",               // 2
      "material:",                    // 3
      "  density: 1000",              // 4
      "  diameter: 1.0e-3",           // 5
      "  youngs_modulus: 1.0e6",      // 6
      "  poisson_ratio: 0.45",        // 7
      "time_step: 8.9e-6",            // 8
      "protocol:",                    // 9
      "  relaxation_steps: 1000",     // 10
      "  shear_steps: 2000",          // 11
      "  record_interval: 100",       // 12
      "  checkpoint_interval: 500",   // 13
      "grid:",                        // 14
      "  sizes: [[20, 8], [24, 8]]",  // 15
      "  alpha: [0.05, 0.07]",        // 16
      "  shear_rate: [1, 10]",        // 17
      "  friction: [0, 0.1]",         // 18
      "  restitution: [0.4]",         // 19
  };
}

inline std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// The valid campaign with line `line` (1-based) replaced.
inline std::string with_line(int line, const std::string& replacement) {
  std::vector<std::string> lines = valid_lines();
  lines.at(static_cast<std::size_t>(line - 1)) = replacement;
  return join(lines);
}

inline Campaign parse(const std::string& text) {
  return parse_campaign(text, test_file);
}

// The error message of `text`, which must fail to parse (a test failure if it does not).
inline std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const CampaignError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no CampaignError for:\n" << text;
  return "";
}

}  // namespace orowan::engine::testing
