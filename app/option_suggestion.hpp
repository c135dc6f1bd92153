#pragma once
// "did you mean --friction?" for an option the command line does not know (CLI11 only says
// "The following arguments were not expected").

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace orowan::app {

// The option of `command` (long or short, with its dashes) nearest to `typed` ("--frction",
// "--mu-pp=0.1"), if one is near enough to be a likely typo: at most a third of its letters
// differ.
std::optional<std::string> nearest_option(const CLI::App& command, const std::string& typed);

// After CLI11 refused arguments of `app`: logs one suggestion per unknown option that has a
// near one in the subcommand given (or in `app` itself).
void suggest_options(const CLI::App& app);

}  // namespace orowan::app
