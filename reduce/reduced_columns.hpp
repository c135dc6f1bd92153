#pragma once
// The columns of the reduced table, in the order they are written to /results/reduced and to
// the CSV file: one place names every column, described as the store's datasets are
// (store_schema::Dataset: name, type, units, long_name, description) and written with the same
// attributes; docs/reduce.md's column list is generated from it (reduced_columns_doc, checked
// by the test reduced_columns_doc_current). Booleans are stored as int8 (0/1).

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "reduce/reduced_run.hpp"
#include "stats/steady_value.hpp"
#include "store/store_schema.hpp"

namespace orowan::reduce {

// One part of a steady value written as a column of its own (`sigma_yy`, `sigma_yy_error`, ...).
struct SteadyPart {
  enum Part : std::uint8_t { mean, error, block_size, reliable };
  stats::SteadyValue ReducedRun::*quantity;
  Part part;
};

using ColumnMember = std::variant<std::string ReducedRun::*, std::int64_t ReducedRun::*,
                                  double ReducedRun::*, bool ReducedRun::*, SteadyPart>;

// The value of one cell: strings, integers, reals and flags (int8 in the store).
using ReducedCell = std::variant<std::string, std::int64_t, double, bool>;

struct ReducedColumn {
  // Its type follows from `member` (bool: int8, strings: as wide as the longest value).
  store_schema::Dataset description;
  ColumnMember member;

  std::string name() const { return std::string(description.name); }
  ReducedCell cell(const ReducedRun& run) const;
};

const std::vector<ReducedColumn>& reduced_columns();

}  // namespace orowan::reduce
