// Writes the column list of docs/reduce.md ("The reduced table") from
// reduce/reduced_columns.cpp, or checks that the document holds it (between the "reduced
// columns" markers), as store_schema_doc does for docs/store.md
// (tests/docs/generated_section.hpp: --print, --check FILE, --write FILE).

#include <fmt/format.h>

#include <sstream>
#include <string>

#include "reduce/reduced_columns.hpp"
#include "tests/docs/generated_section.hpp"

namespace {

namespace schema = orowan::store_schema;

constexpr std::string_view begin_marker = "<!-- reduced columns: begin (reduced_columns_doc) -->";
constexpr std::string_view end_marker = "<!-- reduced columns: end -->";

std::string type_name(schema::Type type) {
  switch (type) {
    case schema::Type::int8:
      return "int8 (0/1)";
    case schema::Type::int64:
      return "int64";
    case schema::Type::float64:
      return "float64";
    case schema::Type::string:
      return "S (as wide as the longest value, at least 16)";
  }
  return "?";
}

std::string column_table() {
  std::ostringstream out;
  out << "\n| column | type | units | description |\n";
  out << "| --- | --- | --- | --- |\n";
  for (const orowan::reduce::ReducedColumn& column : orowan::reduce::reduced_columns()) {
    const schema::Dataset& entry = column.description;
    // A table cell: a '|' of the text (|v_d_measured|) would end the cell.
    std::string description;
    for (const char c : entry.description) description += c == '|' ? "\\|" : std::string(1, c);
    out << fmt::format("| `{}` | {} | {} | {} |\n", entry.name, type_name(entry.type), entry.units,
                       description);
  }
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  return orowan::testing::generated_section_main(
      argc, argv, {begin_marker, end_marker, "reduce/reduced_columns.cpp", column_table()});
}
