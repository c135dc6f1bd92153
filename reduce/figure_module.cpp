#include "figure_module.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "support/child_process.hpp"

namespace orowan::reduce {

namespace {

namespace fs = std::filesystem;

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

// Whether `folder` holds the package orowan with its figures module.
bool holds_figures(const fs::path& folder) {
  return fs::is_regular_file(folder / "orowan" / "figures" / "__init__.py");
}

std::string find_package() {
  if (const std::string configured = environment("OROWAN_PYTHON_PACKAGE"); !configured.empty()) {
    if (!holds_figures(configured))
      throw std::runtime_error(fmt::format(
          "OROWAN_PYTHON_PACKAGE = {}: no orowan/figures/__init__.py in it", configured));
    return configured;
  }
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = executable.parent_path() / ".." / "share" / "orowan" / "python";
    if (holds_figures(installed)) return fs::weakly_canonical(installed).string();
  }
  if (holds_figures(OROWAN_PYTHON_PACKAGE_SOURCE)) return OROWAN_PYTHON_PACKAGE_SOURCE;
  throw std::runtime_error(fmt::format(
      "the Python package orowan (its figures module) was found neither beside the executable "
      "(../share/orowan/python/) nor at {}: set OROWAN_PYTHON_PACKAGE to the folder holding "
      "orowan/, or use --no-figures",
      OROWAN_PYTHON_PACKAGE_SOURCE));
}

// PYTHONPATH with `package` first (the user's own entries after it).
std::string python_path(const std::string& package) {
  const std::string existing = environment("PYTHONPATH");
  return existing.empty() ? package : package + ":" + existing;
}

}  // namespace

FigureTools find_figure_tools() {
  FigureTools tools;
  tools.package = find_package();
  const std::string configured = environment("OROWAN_PYTHON");
  tools.python = configured.empty() ? OROWAN_PYTHON : configured;
  const int status =
      support::run_program({tools.python, "-c", "import matplotlib, h5py, numpy, pandas"});
  if (status == 127)
    throw std::runtime_error(fmt::format(
        "figures need Python 3 with matplotlib, h5py, numpy and pandas, but {} could not be "
        "run: install them (apt-get install python3-matplotlib python3-h5py python3-numpy "
        "python3-pandas), set OROWAN_PYTHON to an interpreter that has them, or use "
        "--no-figures",
        tools.python));
  if (status != 0)
    throw std::runtime_error(fmt::format(
        "figures need matplotlib, h5py, numpy and pandas, and {} lacks at least one of them "
        "(its ImportError is above): apt-get install python3-matplotlib python3-h5py "
        "python3-numpy python3-pandas, set OROWAN_PYTHON to an interpreter that has them, or "
        "use --no-figures",
        tools.python));
  return tools;
}

void make_figures(const FigureTools& tools, const std::string& store_path,
                  const std::string& directory) {
  spdlog::info("figures: {} -m {} {} --out {} (orowan from {})", tools.python, figure_module,
               store_path, directory, tools.package);
  const int status =
      support::run_program({tools.python, "-m", figure_module, store_path, "--out", directory},
                           {"PYTHONPATH=" + python_path(tools.package)});
  if (status != 0)
    throw std::runtime_error(
        fmt::format("the figures ({} -m {}) failed (exit status {}); the message is above",
                    tools.python, figure_module, status));
}

}  // namespace orowan::reduce
