#pragma once
// Complete state of a simulation as named flat arrays, so that a stored copy restores a run
// that continues bit for bit (positions, velocities, spins, forces of the last step, the
// neighbour list and tangential history it was using, the wall state and the step counter).
// Writers (the engine's checkpoint files) store each array as one dataset and each text as one
// string attribute. The layout by format: checkpoint_format.hpp.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace orowan::kernel {

struct Checkpoint {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;
  std::map<std::string, std::string> texts;  // names (the contact law)
};

}  // namespace orowan::kernel
