#pragma once
// The figures (the Python module orowan.figures of python/orowan, on the reader orowan.Store;
// matplotlib) and the Python that draws them: `python -m orowan.figures STORE --out DIRECTORY`
// with the package's folder first on PYTHONPATH.
//
// Package: $OROWAN_PYTHON_PACKAGE if set (a folder holding orowan/), else
// <executable dir>/../share/orowan/python (an installed orowan), else the source tree's python/
// configured in by CMake.
// Python:  $OROWAN_PYTHON if set, else the interpreter CMake configured (OROWAN_PYTHON, default
// /usr/bin/python3: Debian's python3-matplotlib/-h5py/-numpy/-pandas are for it).

#include <string>

namespace orowan::reduce {

inline constexpr const char* figure_module = "orowan.figures";

struct FigureTools {
  std::string python;
  std::string package;  // the folder holding orowan/ (put first on PYTHONPATH)
};

// Throws std::runtime_error with what to install or set if no package or Python is found, or
// if the Python lacks matplotlib, h5py, numpy or pandas.
FigureTools find_figure_tools();

// Runs `python -m orowan.figures STORE --out DIRECTORY` and waits; throws std::runtime_error if
// it fails.
void make_figures(const FigureTools& tools, const std::string& store_path,
                  const std::string& directory);

}  // namespace orowan::reduce
