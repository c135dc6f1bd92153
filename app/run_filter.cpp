#include "app/run_filter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>

#include "app/parameter_names.hpp"

namespace orowan::app {
namespace {

constexpr std::array<std::string_view, 7> keys = {"N_x",      "N_y",         "alpha", "shear_rate",
                                                  "friction", "restitution", "kind"};

bool integer_key(std::string_view key) {
  return key == "N_x" || key == "N_y";
}

double parse_number(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("{}={}: '{}' is not a number", key, text, text));
  }
  if (integer_key(key) && value != std::floor(value)) {
    throw std::invalid_argument(fmt::format("{}={}: expected a whole number of {}", key, text,
                                            key == "N_x" ? "columns" : "rows"));
  }
  return value;
}

bool same(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

// The run's value of `key` (kind: 0 or 1).
double value_of(const StoreRuns& runs, const std::string& key, std::size_t row) {
  if (key == "N_x") return static_cast<double>(runs.cells_x[row]);
  if (key == "N_y") return static_cast<double>(runs.rows[row]);
  if (key == "alpha") return runs.alpha[row];
  if (key == "shear_rate") return runs.shear_rate[row];
  if (key == "friction") return runs.friction[row];
  if (key == "restitution") return runs.restitution[row];
  return static_cast<double>(runs.kind[row]);
}

}  // namespace

std::string filter_keys() {
  std::string text;
  for (const std::string_view key : keys) text += (text.empty() ? "" : ", ") + std::string(key);
  return text;
}

RunFilter parse_run_filter(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    throw std::invalid_argument(
        fmt::format("{}: expected KEY=VALUE[,VALUE...] with KEY one of {}", text, filter_keys()));
  }
  RunFilter filter{.key = campaign_key(text.substr(0, equals)), .values = {}, .text = text};
  if (std::find(keys.begin(), keys.end(), filter.key) == keys.end()) {
    throw std::invalid_argument(
        fmt::format("{}: unknown key '{}': expected one of {} (or the aliases rate, mu_p, e)", text,
                    filter.key, filter_keys()));
  }
  const std::string values = text.substr(equals + 1);
  std::size_t begin = 0;
  while (begin <= values.size()) {
    const std::size_t comma = std::min(values.find(',', begin), values.size());
    const std::string value = values.substr(begin, comma - begin);
    if (value.empty()) {
      throw std::invalid_argument(
          fmt::format("{}: empty value: expected {}=VALUE[,VALUE...]", text, filter.key));
    }
    if (filter.key == "kind") {
      if (value != "relaxation" && value != "shear") {
        throw std::invalid_argument(
            fmt::format("{}: kind '{}': expected relaxation or shear", text, value));
      }
      filter.values.push_back(value == "shear" ? 1.0 : 0.0);
    } else {
      filter.values.push_back(parse_number(filter.key, value));
    }
    begin = comma + 1;
  }
  return filter;
}

bool passes(const RunFilter& filter, const StoreRuns& runs, std::size_t row) {
  const bool shear_only = filter.key == "shear_rate" || filter.key == "friction";
  if (shear_only && !runs.shear(row)) return false;
  const double value = value_of(runs, filter.key, row);
  return std::any_of(filter.values.begin(), filter.values.end(),
                     [value](double wanted) { return same(value, wanted); });
}

std::vector<std::size_t> select_runs(const StoreRuns& runs, const std::vector<RunFilter>& filters) {
  std::vector<std::size_t> rows;
  for (std::size_t row = 0; row < runs.size(); ++row) {
    if (std::all_of(filters.begin(), filters.end(),
                    [&](const RunFilter& filter) { return passes(filter, runs, row); }))
      rows.push_back(row);
  }
  return rows;
}

std::string values_in_store(const StoreRuns& runs, const std::string& key) {
  if (key == "kind") return "relaxation, shear";
  const bool shear_only = key == "shear_rate" || key == "friction";
  std::set<double> values;
  for (std::size_t row = 0; row < runs.size(); ++row)
    if (!shear_only || runs.shear(row)) values.insert(value_of(runs, key, row));
  std::string text;
  for (const double value : values) text += fmt::format("{}{:g}", text.empty() ? "" : ", ", value);
  return text;
}

}  // namespace orowan::app
