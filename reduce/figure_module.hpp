#pragma once
// The figure script (reduce/figures/orowan_figures.py, matplotlib + h5py) and the Python that
// runs it.
//
// Script: $OROWAN_FIGURE_SCRIPT if set, else <executable dir>/../share/orowan/orowan_figures.py
// (an installed orowan), else the source tree's copy configured in by CMake.
// Python:  $OROWAN_PYTHON if set, else the interpreter CMake configured (OROWAN_PYTHON, default
// /usr/bin/python3: Debian's python3-matplotlib/python3-h5py/python3-numpy are for it).

#include <string>

namespace orowan::reduce {

struct FigureTools {
  std::string python;
  std::string script;
};

// Throws std::runtime_error with what to install or set if no script or Python is found, or if
// the Python lacks matplotlib, h5py or numpy.
FigureTools find_figure_tools();

// Runs `python script STORE --out DIRECTORY` and waits; throws std::runtime_error if it fails.
void make_figures(const FigureTools& tools, const std::string& store_path,
                  const std::string& directory);

}  // namespace orowan::reduce
