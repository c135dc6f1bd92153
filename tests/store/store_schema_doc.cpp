// Writes the dataset tables of docs/store.md from store/store_schema.hpp, or checks that the
// document holds them (between the "schema tables" markers), so the two cannot drift apart.
//
//   store_schema_doc --print             the tables, to stdout
//   store_schema_doc --check docs/store.md   exit 1 (and show the tables) if they differ
//   store_schema_doc --write docs/store.md   replace the tables in the document

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <span>
#include <sstream>
#include <string>

#include "store/store_schema.hpp"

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

std::string tables() {
  std::ostringstream out;
  out << begin_marker << "\n";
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
  out << "\n" << end_marker;
  return out.str();
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "--print";
  if (mode == "--print") {
    std::cout << tables() << "\n";
    return 0;
  }
  if (argc < 3) {
    std::cerr << "usage: store_schema_doc --print | --check FILE | --write FILE\n";
    return 2;
  }
  const std::string path = argv[2];
  std::string text = read(path);
  const std::size_t begin = text.find(begin_marker);
  const std::size_t end = text.find(end_marker);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    std::cerr << path << ": no schema tables markers\n";
    return 1;
  }
  const std::size_t stop = end + end_marker.size();
  const std::string expected = tables();
  if (mode == "--write") {
    text.replace(begin, stop - begin, expected);
    std::ofstream(path) << text;
    return 0;
  }
  if (text.compare(begin, stop - begin, expected) != 0) {
    std::cerr << path << " does not match store/store_schema.hpp; regenerate it with\n"
              << "  store_schema_doc --write " << path << "\nExpected:\n"
              << expected << "\n";
    return 1;
  }
  std::cout << path << ": the schema tables match store/store_schema.hpp\n";
  return 0;
}
