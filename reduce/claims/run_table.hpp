#pragma once
// The runs a claims file is evaluated on: the rows of one or several reduced tables, each a
// reduced CSV (`orowan reduce`'s <store>.reduced.csv) or a store's /results/reduced, every row
// labelled with the table it came from. Columns are the reduced table's (docs/reduce.md), read
// by name, so a table written by an older or newer reducer works as long as the columns a
// claim uses are there.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace orowan::reduce::claims {

class RunRow {
 public:
  RunRow(std::string table, std::map<std::string, std::string> fields)
      : table_(std::move(table)), fields_(std::move(fields)) {}

  const std::string& table() const { return table_; }
  bool has(const std::string& column) const;
  // The column's number; NaN for an empty field. Throws std::invalid_argument for a column
  // the table does not have or a field that is no number.
  double number(const std::string& column) const;
  const std::string& text(const std::string& column) const;
  // Pseudo-columns: `window`, the averaged fraction of the series (window_fraction, or from
  // window_records / records in older tables); `size`, "(N_x,N_y)" (text only).
  std::string size() const;

 private:
  std::string table_;
  std::map<std::string, std::string> fields_;
};

struct NamedTable {
  std::string label;  // how claims name it (tables: [...]): "slice", "sizes", ...
  std::string path;
  std::vector<RunRow> rows;
};

// "label=path" or "path" (label: the file name without .reduced.csv, .csv or .h5). A store
// (an HDF5 file) is read from /results/reduced; anything else as CSV. Throws
// std::runtime_error naming the file for a store without /results/reduced ("run orowan reduce
// first"), a malformed CSV (csv_table.hpp) or a table without the columns every claim needs
// (id, N_x, N_y, shear_rate).
NamedTable load_table(const std::string& argument);

// The label a path gets by default: paper-slice.reduced.csv -> paper-slice.
std::string default_label(const std::string& path);

}  // namespace orowan::reduce::claims
