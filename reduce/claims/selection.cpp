#include "reduce/claims/selection.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace orowan::reduce::claims {

bool same_value(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

namespace {

bool passes(const RunRow& row, const ColumnFilter& filter) {
  const double value = row.number(filter.column);
  if (!filter.values.empty())
    return std::any_of(filter.values.begin(), filter.values.end(),
                       [&](double wanted) { return same_value(value, wanted); });
  return (!filter.minimum || value >= *filter.minimum * (1 - 1e-12)) &&
         (!filter.maximum || value <= *filter.maximum * (1 + 1e-12));
}

bool passes(const RunRow& row, const Selection& selection) {
  if (!selection.tables.empty() && std::find(selection.tables.begin(), selection.tables.end(),
                                             row.table()) == selection.tables.end())
    return false;
  for (const ColumnFilter& filter : selection.filters)
    if (!passes(row, filter)) return false;
  if (!selection.sizes.empty() &&
      std::none_of(selection.sizes.begin(), selection.sizes.end(), [&](const auto& size) {
        return row.number("N_x") == size[0] && row.number("N_y") == size[1];
      }))
    return false;
  if (selection.valid && (row.number("numerically_valid") != 0) != *selection.valid) return false;
  if (selection.regime == RegimeFilter::measured_single &&
      row.number("measured_single_dislocation") == 0)
    return false;
  if (selection.regime == RegimeFilter::proxy_single && row.number("single_dislocation") == 0)
    return false;
  return true;
}

std::string values_text(const std::vector<double>& values) {
  const std::string text = fmt::format("{:g}", fmt::join(values, ", "));
  return values.size() == 1 ? text : fmt::format("{{{}}}", text);
}

}  // namespace

Selection narrowed(const Selection& base, const Selection& extra) {
  Selection selection = base;
  for (const ColumnFilter& filter : extra.filters) {
    std::erase_if(selection.filters,
                  [&](const ColumnFilter& old) { return old.column == filter.column; });
    selection.filters.push_back(filter);
  }
  if (!extra.tables.empty()) selection.tables = extra.tables;
  if (!extra.sizes.empty()) selection.sizes = extra.sizes;
  if (extra.valid) selection.valid = extra.valid;
  if (extra.regime != RegimeFilter::any) selection.regime = extra.regime;
  if (extra.lowest_rates) selection.lowest_rates = extra.lowest_rates;
  return selection;
}

std::vector<const RunRow*> select_rows(const std::vector<NamedTable>& tables,
                                       const Selection& selection) {
  std::vector<const RunRow*> rows;
  for (const NamedTable& table : tables)
    for (const RunRow& row : table.rows)
      if (passes(row, selection)) rows.push_back(&row);
  if (selection.lowest_rates) {
    std::set<double> rates;
    for (const RunRow* row : rows) rates.insert(row->number("shear_rate"));
    std::set<double> kept;
    for (const double rate : rates)
      if (static_cast<int>(kept.size()) < *selection.lowest_rates) kept.insert(rate);
    std::erase_if(rows,
                  [&](const RunRow* row) { return !kept.contains(row->number("shear_rate")); });
  }
  return rows;
}

std::string Selection::description() const {
  std::vector<std::string> parts;
  if (!tables.empty()) {
    std::string names;
    for (const std::string& table : tables) names += (names.empty() ? "" : "+") + table;
    parts.push_back(names);
  }
  if (!sizes.empty()) {
    std::vector<std::string> texts;
    for (const auto& size : sizes) texts.push_back(fmt::format("({},{})", size[0], size[1]));
    parts.push_back(fmt::format("{}", fmt::join(texts, " ")));
  }
  for (const ColumnFilter& filter : filters) {
    if (!filter.values.empty())
      parts.push_back(filter.column + " " + values_text(filter.values));
    else
      parts.push_back(
          filter.minimum && filter.maximum
              ? fmt::format("{:g} <= {} <= {:g}", *filter.minimum, filter.column, *filter.maximum)
          : filter.minimum ? fmt::format("{} >= {:g}", filter.column, *filter.minimum)
                           : fmt::format("{} <= {:g}", filter.column, *filter.maximum));
  }
  if (valid) parts.push_back(*valid ? "valid" : "invalid");
  if (regime == RegimeFilter::measured_single) parts.push_back("one measured dislocation");
  if (regime == RegimeFilter::proxy_single) parts.push_back("N(6-Z) alpha^1.5 <= 0.5");
  if (lowest_rates) parts.push_back(fmt::format("{} lowest rate(s)", *lowest_rates));
  return parts.empty() ? "every run" : fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace orowan::reduce::claims
