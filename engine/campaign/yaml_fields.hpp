#pragma once
// Typed reading of a YAML campaign with errors that point into the file.
//
// Every failure throws CampaignError with the message
//   "<file>:<line>:<column>: <key>: <value>: <what is expected>"
// (line and column 1-based, from yaml-cpp's Mark of the offending node), e.g.
//   "campaigns/x.yaml:12:13: grid.alpha[2]: 0.7: must be in (0, 0.5) (overlap in units of d)".

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/campaign/campaign.hpp"

namespace orowan::engine {

// A check of a value already read: returns what is expected if the value is out of range.
template <typename T>
using RangeCheck = std::function<std::optional<std::string>(const T&)>;

// One key of a YAML map that the schema expects, and what it is (for "missing key" errors).
struct ExpectedKey {
  std::string_view name;
  std::string description;  // e.g. "a number > 0 [kg/m^3]"
  bool optional = false;    // may be left out (require_keys does not ask for it)
};

class YamlFields {
 public:
  explicit YamlFields(std::string source_path) : source_path_(std::move(source_path)) {}

  const std::string& source_path() const { return source_path_; }

  // "<file>:<line>:<column>" of a node (the file alone if the node carries no mark).
  std::string location(const YAML::Mark& mark) const;

  [[noreturn]] void fail(const YAML::Mark& mark, std::string_view key, std::string_view value,
                         std::string_view expected) const;
  [[noreturn]] void fail(const YAML::Node& node, std::string_view key,
                         std::string_view expected) const;

  // `node` (at `key`, "" for the document) must be a map holding exactly the expected keys,
  // each once: unknown, duplicate and missing keys are errors.
  void require_keys(const YAML::Node& node, std::string_view key,
                    const std::vector<ExpectedKey>& expected) const;

  // A plain (unquoted) scalar that is a finite number: 8.9e-6, 0.45, 1000.
  double number(const YAML::Node& node, std::string_view key,
                const RangeCheck<double>& check = {}) const;
  // A whole number; written as 1000000 or, if exact, as 1e6.
  long whole_number(const YAML::Node& node, std::string_view key,
                    const RangeCheck<long>& check = {}) const;
  // A non-empty scalar read as text.
  std::string text(const YAML::Node& node, std::string_view key,
                   const RangeCheck<std::string>& check = {}) const;
  // A non-empty sequence of `of` (plural, for messages); the caller checks the elements.
  void require_list(const YAML::Node& node, std::string_view key, std::string_view of) const;
  // A non-empty list of distinct numbers, each passing `check`.
  std::vector<double> number_list(const YAML::Node& node, std::string_view key,
                                  const RangeCheck<double>& check = {}) const;

  // `key[index]`, `parent.key`.
  static std::string element(std::string_view key, std::size_t index);
  static std::string member(std::string_view parent, std::string_view key);

 private:
  std::string source_path_;
};

// The node's text for an error message: the scalar itself, or a short flow-style rendering of
// a list or map.
std::string quoted_value(const YAML::Node& node);

}  // namespace orowan::engine
