#pragma once
// The columns of the reduced table, in the order they are written to /results/reduced and to
// the CSV file: one place names every column, its unit and meaning (docs/reduce.md lists
// them). Booleans are stored as int8 (0/1).

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "reduce/reduced_run.hpp"

namespace orowan::reduce {

using ColumnMember = std::variant<std::string ReducedRun::*, std::int64_t ReducedRun::*,
                                  double ReducedRun::*, bool ReducedRun::*>;

struct ReducedColumn {
  const char* name;
  const char* unit;  // "" for dimensionless
  const char* meaning;
  ColumnMember member;
};

const std::vector<ReducedColumn>& reduced_columns();

}  // namespace orowan::reduce
