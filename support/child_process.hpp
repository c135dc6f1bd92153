#pragma once
// Running another program (the figures' Python, LAMMPS in the benchmarks) without a shell.

#include <string>
#include <vector>

namespace orowan::support {

// Runs `arguments[0]` (looked up on PATH) with the given arguments, waits for it, and returns
// its exit status: 127 if it could not be started, 128 + N if it was killed by signal N.
// The child gets this process's environment with `settings` ("NAME=value") put in place of
// any variable of the same name.
int run_program(const std::vector<std::string>& arguments,
                const std::vector<std::string>& settings = {});

}  // namespace orowan::support
