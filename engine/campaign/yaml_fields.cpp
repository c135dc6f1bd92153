#include "engine/campaign/yaml_fields.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <set>

namespace orowan::engine {
namespace {

constexpr std::size_t max_value_length = 60;

bool has_mark(const YAML::Mark& mark) {
  return mark.line >= 0 && mark.column >= 0;
}

// A quoted scalar ('0.3' or "0.3") is a string in YAML even if it reads like a number.
bool is_plain_scalar(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() != "!";
}

std::string describe_kind(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  if (!is_plain_scalar(node)) return "a quoted string";
  return "a scalar";
}

std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || text.empty()) return {};
  return value;
}

}  // namespace

std::string quoted_value(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(empty)";
  std::string text;
  if (node.IsScalar()) {
    text = is_plain_scalar(node) ? node.Scalar() : fmt::format("\"{}\"", node.Scalar());
  } else {
    YAML::Emitter emitter;
    emitter << YAML::Flow << node;
    text = emitter.c_str();
  }
  if (text.size() > max_value_length) text = text.substr(0, max_value_length - 3) + "...";
  return text;
}

std::string YamlFields::location(const YAML::Mark& mark) const {
  if (!has_mark(mark)) return source_path_;
  return fmt::format("{}:{}:{}", source_path_, mark.line + 1, mark.column + 1);
}

void YamlFields::fail(const YAML::Mark& mark, std::string_view key, std::string_view value,
                      std::string_view expected) const {
  throw CampaignError(location(mark),
                      fmt::format("{}: {}: {}", key.empty() ? "(document)" : key, value, expected));
}

void YamlFields::fail(const YAML::Node& node, std::string_view key,
                      std::string_view expected) const {
  fail(node.Mark(), key, quoted_value(node), expected);
}

std::string YamlFields::element(std::string_view key, std::size_t index) {
  return fmt::format("{}[{}]", key, index);
}

std::string YamlFields::member(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

void YamlFields::require_keys(const YAML::Node& node, std::string_view key,
                              const std::vector<ExpectedKey>& expected) const {
  std::string names;
  for (const ExpectedKey& k : expected) names += (names.empty() ? "" : ", ") + std::string(k.name);
  if (!node.IsMap()) {
    fail(node, key,
         fmt::format("expected a map with the keys {}, got {}", names, describe_kind(node)));
  }
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const YAML::Node& name_node = entry.first;
    const std::string name = name_node.IsScalar() ? name_node.Scalar() : quoted_value(name_node);
    const std::string path = member(key, name);
    bool known = false;
    for (const ExpectedKey& k : expected) known = known || k.name == name;
    if (!known)
      fail(name_node.Mark(), path, "unknown key", fmt::format("expected one of {}", names));
    if (!seen.insert(name).second) {
      fail(name_node.Mark(), path, "duplicate key", "each key may appear once");
    }
  }
  for (const ExpectedKey& k : expected) {
    if (!k.optional && !seen.contains(std::string(k.name))) {
      fail(node.Mark(), member(key, k.name), "missing", fmt::format("expected {}", k.description));
    }
  }
}

double YamlFields::number(const YAML::Node& node, std::string_view key,
                          const RangeCheck<double>& check) const {
  std::optional<double> value;
  if (is_plain_scalar(node)) value = parse_number(node.Scalar());
  if (!value) fail(node, key, fmt::format("expected a number, got {}", describe_kind(node)));
  if (!std::isfinite(*value)) fail(node, key, "expected a finite number");
  if (check) {
    if (const auto expected = check(*value)) fail(node, key, *expected);
  }
  return *value;
}

long YamlFields::whole_number(const YAML::Node& node, std::string_view key,
                              const RangeCheck<long>& check) const {
  std::optional<double> value;
  if (is_plain_scalar(node)) value = parse_number(node.Scalar());
  // Whole numbers beyond 2^53 are not exact in the double read above; no count comes close.
  constexpr double largest_exact = 9007199254740992.0;
  if (!value || !std::isfinite(*value) || *value != std::floor(*value) ||
      std::abs(*value) > largest_exact) {
    fail(node, key, fmt::format("expected a whole number, got {}", describe_kind(node)));
  }
  const long whole = static_cast<long>(*value);
  if (check) {
    if (const auto expected = check(whole)) fail(node, key, *expected);
  }
  return whole;
}

std::string YamlFields::text(const YAML::Node& node, std::string_view key,
                             const RangeCheck<std::string>& check) const {
  if (!node.IsScalar() || node.Scalar().empty()) {
    fail(node, key, fmt::format("expected non-empty text, got {}", describe_kind(node)));
  }
  if (check) {
    if (const auto expected = check(node.Scalar())) fail(node, key, *expected);
  }
  return node.Scalar();
}

void YamlFields::require_list(const YAML::Node& node, std::string_view key,
                              std::string_view of) const {
  if (!node.IsSequence()) {
    fail(node, key, fmt::format("expected a list of {}, got {}", of, describe_kind(node)));
  }
  if (node.size() == 0) fail(node, key, fmt::format("expected a non-empty list of {}", of));
}

std::vector<double> YamlFields::number_list(const YAML::Node& node, std::string_view key,
                                            const RangeCheck<double>& check) const {
  require_list(node, key, "numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const double value = number(node[i], element(key, i), check);
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (values[j] == value) {
        fail(node[i], element(key, i),
             fmt::format("repeats {}; each value may appear once", element(key, j)));
      }
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace orowan::engine
