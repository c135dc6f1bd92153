// Writes the dataset tables of docs/store.md from store/store_schema.hpp, or checks that the
// document holds them (between the "schema tables" markers), so the two cannot drift apart
// (tests/docs/generated_section.hpp: --print, --check FILE, --write FILE).

#include <fmt/format.h>

#include <span>
#include <sstream>
#include <string>

#include "store/store_schema.hpp"
#include "tests/docs/generated_section.hpp"

namespace {

namespace schema = orowan::store_schema;

constexpr std::string_view begin_marker = "<!-- schema tables: begin (store_schema_doc) -->";
constexpr std::string_view end_marker = "<!-- schema tables: end -->";

std::string type_name(const schema::Dataset& entry) {
  switch (entry.type) {
    case schema::Type::int8:
      return "int8";
    case schema::Type::int64:
      return "int64";
    case schema::Type::float64:
      return "float64";
    case schema::Type::string:
      return entry.width > 0 ? fmt::format("S{}", entry.width) : "S";
  }
  return "?";
}

void table(std::ostream& out, std::string_view title, std::span<const schema::Dataset> entries) {
  out << "\n" << title << "\n\n";
  out << "| dataset | type | units | long_name | description |\n";
  out << "| --- | --- | --- | --- | --- |\n";
  for (const schema::Dataset& entry : entries) {
    out << fmt::format("| `{}` | {} | {} | {} | {} |\n", entry.name, type_name(entry), entry.units,
                       entry.long_name, entry.description);
  }
}

// The coded columns of `entries`: CF flag_values (0, 1, ... of the column's type) and
// flag_meanings, written as attributes of the dataset.
void flag_rows(std::ostream& out, std::string_view group,
               std::span<const schema::Dataset> entries) {
  for (const schema::Dataset& entry : entries) {
    if (entry.flag_meanings.empty()) continue;
    std::string values;
    for (std::size_t k = 0; k < schema::flag_count(entry.flag_meanings); ++k)
      values += fmt::format("{}{}", k ? ", " : "", k);
    out << fmt::format("| `{}/{}` | {} [{}] | `{}` |\n", group, entry.name, type_name(entry),
                       values, entry.flag_meanings);
  }
}

std::string tables() {
  std::ostringstream out;
  const schema::Dataset yaml[] = {schema::campaign_yaml};
  table(out, "`/campaign` (a string scalar):", yaml);
  table(out,
        "`/results/runs/` parameters, columns [run], written at creation:", schema::run_parameters);
  table(out, "`/results/runs/` state, columns [run], written by the master:", schema::run_state);
  table(out, "`/provenance/runs/` columns [run]:", schema::provenance_runs);
  table(out,
        "`/provenance/runs/` phase times, columns [run] (NaN unless the run was timed with "
        "`--profile`):",
        schema::provenance_phase_seconds);
  table(out, "`/results/series/` float64 [run, record], one row per shear run:", schema::series);
  table(out, "`/results/relaxed/` [run, particle] and `/results/final/` [run, particle]:",
        schema::particle_fields);
  table(out,
        "`/results/snapshots/` [run, snapshot] (only with `protocol.snapshot_interval`), beside "
        "the fields of `/results/final/` as [run, snapshot, particle]:",
        schema::snapshot_times);
  const schema::Dataset scales[] = {schema::run_scale, schema::record_scale, schema::particle_scale,
                                    schema::snapshot_scale};
  table(out, "Dimension scales, int64 (in each group whose datasets have that dimension):", scales);
  out << "\nColumns of codes, with the CF attributes `flag_values` (an array of the dataset's "
         "type) and `flag_meanings` (the words of the codes in that order, space-separated):\n\n";
  out << "| dataset | flag_values | flag_meanings |\n";
  out << "| --- | --- | --- |\n";
  flag_rows(out, "/results/runs", schema::run_parameters);
  flag_rows(out, "/results/runs", schema::run_state);
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  return orowan::testing::generated_section_main(
      argc, argv, {begin_marker, end_marker, "store/store_schema.hpp", tables()});
}
