#pragma once
// LAMMPS' timing line at the end of a run,
//   "Loop time of 7.1234 on 1 procs for 10000 steps with 4221 atoms",
// and the speed it implies in particle-steps per second (atoms, walls included, x steps / time).

#include <string_view>

namespace orowan::reference {

struct LoopTime {
  double seconds = 0.0;
  int processes = 0;
  long steps = 0;
  long atoms = 0;

  double particle_steps_per_second() const {
    return static_cast<double>(atoms) * static_cast<double>(steps) / seconds;
  }
};

// The last "Loop time" line of a LAMMPS log; throws std::runtime_error if there is none.
LoopTime parse_loop_time(std::string_view log);

}  // namespace orowan::reference
