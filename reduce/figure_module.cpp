#include "figure_script.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "support/child_process.hpp"

namespace orowan::reduce {

namespace {

namespace fs = std::filesystem;

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

std::string find_script() {
  if (const std::string configured = environment("OROWAN_FIGURE_SCRIPT"); !configured.empty()) {
    if (!fs::is_regular_file(configured))
      throw std::runtime_error(fmt::format("OROWAN_FIGURE_SCRIPT = {}: no such file", configured));
    return configured;
  }
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed =
        executable.parent_path() / ".." / "share" / "orowan" / "orowan_figures.py";
    if (fs::is_regular_file(installed)) return fs::weakly_canonical(installed).string();
  }
  if (fs::is_regular_file(OROWAN_FIGURE_SCRIPT_SOURCE)) return OROWAN_FIGURE_SCRIPT_SOURCE;
  throw std::runtime_error(fmt::format(
      "the figure script orowan_figures.py was found neither beside the executable "
      "(../share/orowan/) nor at {}: set OROWAN_FIGURE_SCRIPT to its path, or use --no-figures",
      OROWAN_FIGURE_SCRIPT_SOURCE));
}

}  // namespace

FigureTools find_figure_tools() {
  FigureTools tools;
  tools.script = find_script();
  const std::string configured = environment("OROWAN_PYTHON");
  tools.python = configured.empty() ? OROWAN_PYTHON : configured;
  const int status = support::run_program({tools.python, "-c", "import matplotlib, h5py, numpy"});
  if (status == 127)
    throw std::runtime_error(fmt::format(
        "figures need Python 3 with matplotlib, h5py and numpy, but {} could not be run: "
        "install them (apt-get install python3-matplotlib python3-h5py python3-numpy), set "
        "OROWAN_PYTHON to an interpreter that has them, or use --no-figures",
        tools.python));
  if (status != 0)
    throw std::runtime_error(fmt::format(
        "figures need matplotlib, h5py and numpy, and {} lacks at least one of them (its "
        "ImportError is above): apt-get install python3-matplotlib python3-h5py python3-numpy, "
        "set OROWAN_PYTHON to an interpreter that has them, or use --no-figures",
        tools.python));
  return tools;
}

void make_figures(const FigureTools& tools, const std::string& store_path,
                  const std::string& directory) {
  spdlog::info("figures: {} {} {} --out {}", tools.python, tools.script, store_path, directory);
  const int status = support::run_program({tools.python, tools.script, store_path, "--out", directory});
  if (status != 0)
    throw std::runtime_error(
        fmt::format("the figure script {} failed (exit status {}); its message is above",
                    tools.script, status));
}

}  // namespace orowan::reduce
