#include "lammps_loop_time.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace orowan::reference {

LoopTime parse_loop_time(std::string_view log) {
  constexpr std::string_view marker = "Loop time of ";
  const std::size_t at = log.rfind(marker);
  if (at == std::string_view::npos) {
    throw std::runtime_error("LAMMPS log has no 'Loop time of ...' line (did the run finish?)");
  }
  const std::size_t end = log.find('\n', at);
  const std::string line(log.substr(at, end == std::string_view::npos ? end : end - at));
  LoopTime t;
  if (std::sscanf(line.c_str(), "Loop time of %lf on %d procs for %ld steps with %ld atoms",
                  &t.seconds, &t.processes, &t.steps, &t.atoms) != 4) {
    throw std::runtime_error("cannot parse LAMMPS timing line '" + line +
                             "': expected 'Loop time of T on P procs for N steps with M atoms'");
  }
  return t;
}

}  // namespace orowan::reference
