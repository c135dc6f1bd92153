#pragma once
// Where and how `orowan` logs: every spdlog message goes to stderr, so that stdout carries only
// a command's own output (plan and status tables, reports) and `orowan plan x.yaml > plan.txt`
// still shows its errors. Colour (`--color auto|always|never`) is for a person at a terminal:
// `auto` colours only if stderr is a terminal and nothing says otherwise: NO_COLOR set to any
// value (https://no-color.org), or an MPI or batch launcher (Open MPI gives every rank a
// pseudo-terminal, so ESC[32m would end up in the redirected log of `mpirun ... > log`).

#include <string>

namespace orowan::app {

enum class ColorChoice { automatic, always, never };

// "auto", "always" or "never" (the values of --color).
ColorChoice color_choice(const std::string& name);

// Whether `choice` colours the log in this process's environment.
bool colors_log(ColorChoice choice);

// Makes the default logger write to stderr, coloured per `choice`, keeping its level.
void set_up_logging(ColorChoice choice);

// A bad-input diagnostic in the form compilers use, without timestamp or level prefix:
//   "<location>: error: <problem>"   e.g. "bad.yaml:12:5: error: grid.alpha[0]: 0.6: must be ..."
// (editors and CI turn such lines into links to the file and line). Through spdlog, to stderr.
void log_input_error(const std::string& location, const std::string& problem);

}  // namespace orowan::app
