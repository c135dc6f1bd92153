#include "engine/store/mpi_io_layer.hpp"

#include <mpi.h>

#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace orowan::engine {

std::string mpi_io_layer() {
  std::ifstream maps("/proc/self/maps");
  std::set<std::string> filesystems, romio;
  bool ompio = false;
  const std::regex component(R"(mca_(io|fs|common)_([A-Za-z0-9]+)\.so)");
  for (std::string line; std::getline(maps, line);) {
    std::smatch match;
    if (!std::regex_search(line, match, component)) continue;
    const std::string framework = match[1], name = match[2];
    if (framework == "common" && name == "ompio") ompio = true;
    if (framework == "fs") filesystems.insert(name);
    if (framework == "io" && name.starts_with("romio")) romio.insert(name);
  }
  if (ompio) {
    std::string text = "OMPIO (fs";
    for (const std::string& fs : filesystems) text += " " + fs;
    return text + ")";
  }
  if (!romio.empty()) return "ROMIO (" + *romio.begin() + ")";
  return "unknown";
}

std::string mpi_library_version() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING] = {};
  int length = 0;
  MPI_Get_library_version(text, &length);
  std::string version(text, static_cast<std::size_t>(length));
  return version.substr(0, version.find('\n'));
}

}  // namespace orowan::engine
