#include "reduce/claims/run_table.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "hdf5/dataset.hpp"
#include "hdf5/error.hpp"
#include "hdf5/file.hpp"
#include "reduce/claims/csv_table.hpp"
#include "reduce/reduced_columns.hpp"
#include "store/store_identity.hpp"
#include "store/store_layout.hpp"

namespace orowan::reduce::claims {

bool RunRow::has(const std::string& column) const {
  return column == "size" || column == "window" || fields_.contains(column);
}

const std::string& RunRow::text(const std::string& column) const {
  const auto found = fields_.find(column);
  if (found == fields_.end())
    throw std::invalid_argument(
        fmt::format("table {} has no column '{}' (docs/reduce.md lists the reduced table's "
                    "columns)",
                    table_, column));
  return found->second;
}

double RunRow::number(const std::string& column) const {
  if (column == "window") {
    if (fields_.contains("window_fraction")) return number("window_fraction");
    // Tables written before the window_fraction column: the averaged share of the records,
    // window_records = records - floor((1 - fraction) records), to the 2 decimals --window takes.
    return std::round(100.0 * number("window_records") / number("records")) / 100.0;
  }
  const std::string& field = text(column);
  if (field.empty() || field == "nan" || field == "NaN")
    return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size())
    throw std::invalid_argument(
        fmt::format("table {}: column '{}': '{}' is not a number", table_, column, field));
  return value;
}

std::string RunRow::size() const {
  return fmt::format("({},{})", text("N_x"), text("N_y"));
}

std::string default_label(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (const char* suffix : {".reduced.csv", ".csv", ".h5"}) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.ends_with(s)) return name.substr(0, name.size() - s.size());
  }
  return name;
}

namespace {

std::vector<RunRow> rows_of_csv(const std::string& path, const std::string& label) {
  const CsvTable csv = read_csv(path);
  std::vector<RunRow> rows;
  for (const std::vector<std::string>& fields : csv.rows) {
    std::map<std::string, std::string> named;
    for (std::size_t i = 0; i < fields.size(); ++i) named[csv.header[i]] = fields[i];
    rows.emplace_back(label, std::move(named));
  }
  return rows;
}

// /results/reduced: one dataset per column of reduce/reduced_columns.hpp; numbers are written
// with %.17g so that a store and its CSV give the same rows.
std::vector<RunRow> rows_of_store(const std::string& path, const std::string& label) {
  const hdf5::ErrorStackSilencer silencer;
  const hdf5::File file =
      hdf5::File::open(path, hdf5::File::Mode::read_only, hdf5::serial_file_access(false));
  const char* reduced = store_layout::reduced;
  if (!hdf5::exists(file, reduced))
    throw std::runtime_error(
        fmt::format("{}: the store has no reduced table ({}): run `orowan reduce {}` first", path,
                    reduced, path));
  const hdf5::Group group = hdf5::Group::open(file, reduced);
  std::map<std::string, std::vector<std::string>> columns;
  std::size_t row_count = 0;
  for (const ReducedColumn& column : reduced_columns()) {
    const std::string name = column.name();
    if (!hdf5::exists(group, name)) continue;
    std::vector<std::string> texts;
    switch (column.description.type) {
      case store_schema::Type::string:
        texts = hdf5::Dataset::open(group, name).read_strings();
        break;
      case store_schema::Type::int8:
        for (const std::int8_t value : hdf5::read_vector<std::int8_t>(group, name))
          texts.push_back(value ? "1" : "0");
        break;
      case store_schema::Type::int64:
        for (const std::int64_t value : hdf5::read_vector<std::int64_t>(group, name))
          texts.push_back(std::to_string(value));
        break;
      case store_schema::Type::float64:
        for (const double value : hdf5::read_vector<double>(group, name))
          texts.push_back(std::isnan(value) ? "" : fmt::format("{:.17g}", value));
        break;
    }
    row_count = texts.size();
    columns[name] = std::move(texts);
  }
  std::vector<RunRow> rows;
  for (std::size_t row = 0; row < row_count; ++row) {
    std::map<std::string, std::string> named;
    for (const auto& [name, texts] : columns) named[name] = texts.at(row);
    rows.emplace_back(label, std::move(named));
  }
  return rows;
}

}  // namespace

NamedTable load_table(const std::string& argument) {
  NamedTable table;
  const std::size_t equals = argument.find('=');
  table.path = equals == std::string::npos ? argument : argument.substr(equals + 1);
  table.label = equals == std::string::npos ? default_label(argument) : argument.substr(0, equals);
  if (!std::filesystem::is_regular_file(table.path))
    throw std::runtime_error(fmt::format("{}: no such file", table.path));
  const bool is_store =
      store_layout::identify_store_file(table.path).kind == store_layout::StoreFileKind::store;
  table.rows =
      is_store ? rows_of_store(table.path, table.label) : rows_of_csv(table.path, table.label);
  for (const char* required : {"id", "N_x", "N_y", "shear_rate"})
    if (!table.rows.empty() && !table.rows.front().has(required))
      throw std::runtime_error(fmt::format(
          "{}: no column '{}': expected a reduced table (orowan reduce's CSV or a store)",
          table.path, required));
  return table;
}

}  // namespace orowan::reduce::claims
