#include "app/option_suggestion.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace orowan::app {
namespace {

// Levenshtein distance: single-letter insertions, deletions and substitutions.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

// "--mu-pp=0.1" -> "mu_pp": dashes inside a name count as underscores, as the options take both.
std::string bare_name(const std::string& typed) {
  std::string name = typed.substr(0, typed.find('='));
  name.erase(0, name.find_first_not_of('-'));
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace

std::optional<std::string> nearest_option(const CLI::App& command, const std::string& typed) {
  const std::string wanted = bare_name(typed);
  if (wanted.empty()) return std::nullopt;
  std::optional<std::string> best;
  std::size_t best_distance = wanted.size() / 3 + 1;  // farther is no typo
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) {
      const std::size_t distance = edit_distance(wanted, bare_name(name));
      if (distance < best_distance) {
        best_distance = distance;
        best = "--" + name;
      }
    }
    for (const std::string& name : option->get_snames()) {
      if (wanted.size() == 1 && wanted == name && best_distance > 0) {
        best_distance = 0;
        best = "-" + name;
      }
    }
  }
  return best;
}

void suggest_options(const CLI::App& app) {
  const std::vector<CLI::App*> given = app.get_subcommands();
  const CLI::App& command = given.empty() ? app : *given.front();
  for (const std::string& argument : app.remaining(true)) {
    if (argument.size() < 2 || argument[0] != '-') continue;
    if (const std::optional<std::string> near = nearest_option(command, argument)) {
      spdlog::error("{}: unknown option; did you mean {}? (`orowan {} --help` lists them all)",
                    argument, *near, command.get_name());
    } else {
      spdlog::error("{}: unknown option (`orowan {} --help` lists them all)", argument,
                    command.get_name());
    }
  }
}

}  // namespace orowan::app
