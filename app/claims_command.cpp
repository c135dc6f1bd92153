// `orowan claims CLAIMS.yaml TABLE...`: a study's claims evaluated on reduced tables, one
// verdict per claim (reduce/claims/, docs/reduce.md "Claims"). A TABLE is a reduced CSV or a
// store (its /results/reduced), optionally labelled `label=path` so that claims can name it.
// The verdict table goes to stdout as Markdown (or CSV / JSON with --format); --csv, --json and
// --markdown write the other forms to files too.

#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "reduce/claims/claims_file.hpp"
#include "reduce/claims/claims_report.hpp"
#include "reduce/claims/run_table.hpp"

namespace orowan::app {

namespace {

struct ClaimsArguments {
  std::string claims_file;
  std::vector<std::string> tables;
  std::string format = "markdown";
  std::string markdown, csv, json;
};

void write_to(const std::string& path, const std::vector<reduce::claims::ClaimResult>& results,
              void (*writer)(std::ostream&, const std::vector<reduce::claims::ClaimResult>&)) {
  if (path.empty()) return;
  std::ofstream stream(path);
  if (!stream) throw std::runtime_error(path + ": cannot be written");
  writer(stream, results);
  spdlog::info("claims: {}", path);
}

int claims(const ClaimsArguments& arguments) {
  namespace claims = reduce::claims;
  std::vector<claims::Claim> list;
  std::vector<claims::NamedTable> tables;
  try {
    list = claims::read_claims_file(arguments.claims_file);
    for (const std::string& table : arguments.tables) {
      tables.push_back(claims::load_table(table));
      for (std::size_t i = 0; i + 1 < tables.size(); ++i)
        if (tables[i].label == tables.back().label) {
          spdlog::error("{} and {} have the same label '{}': name them label=path", tables[i].path,
                        tables.back().path, tables.back().label);
          return bad_input;
        }
    }
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return bad_input;
  }
  std::vector<claims::ClaimResult> results;
  try {
    results = claims::evaluate_claims(list, tables);
  } catch (const std::invalid_argument& error) {
    spdlog::error("{}", error.what());
    return bad_input;
  }
  if (arguments.format == "csv")
    claims::write_csv(std::cout, results);
  else if (arguments.format == "json")
    claims::write_json(std::cout, results);
  else
    claims::write_markdown(std::cout, results);
  std::cout << std::flush;
  try {
    write_to(arguments.markdown, results, claims::write_markdown);
    write_to(arguments.csv, results, claims::write_csv);
    write_to(arguments.json, results, claims::write_json);
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return bad_input;
  }
  std::size_t counts[3] = {0, 0, 0};
  for (const claims::ClaimResult& result : results) ++counts[static_cast<int>(result.verdict.kind)];
  spdlog::info("{} claims: {} hold, {} differ, {} untested", results.size(), counts[0], counts[1],
               counts[2]);
  return done;
}

}  // namespace

void add_claims_command(CLI::App& app, int& exit_code) {
  auto arguments = std::make_shared<ClaimsArguments>();
  CLI::App* command = app.add_subcommand(
      "claims",
      "Evaluate a study's claims (a YAML claims file, e.g. campaigns/paper.claims.yaml) on reduced "
      "tables: each claim's statistic with its error, the study's value and a verdict (holds, "
      "differs or untested) with its reason");
  command->add_option("claims_file", arguments->claims_file, "YAML claims file")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("tables", arguments->tables,
                   "reduced tables: <store>.reduced.csv files or stores (/results/reduced), each "
                   "optionally as label=path (default label: the file name without "
                   ".reduced.csv or .h5)")
      ->required();
  command->add_option("--format", arguments->format, "what goes to stdout")
      ->check(CLI::IsMember({"markdown", "csv", "json"}))
      ->default_val("markdown");
  command->add_option("--markdown", arguments->markdown, "also write the Markdown table here");
  command->add_option("--csv", arguments->csv, "also write the verdicts as CSV here");
  command->add_option("--json", arguments->json, "also write the verdicts as JSON here");
  command->callback([arguments, &exit_code] { exit_code = claims(*arguments); });
}

}  // namespace orowan::app
