// The reader of LAMMPS' timing line (reference/lammps_loop_time.hpp), on the line as LAMMPS
// 29 Sep 2021 prints it; the speed is atoms x steps / seconds by definition.

#include "reference/lammps_loop_time.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace orowan {
namespace {

TEST(LammpsLoopTime, ReadsTheLastTimingLineOfALog) {
  const char* log =
      "Loop time of 0.5 on 1 procs for 10 steps with 2 atoms\n"
      "\n"
      "Performance: 1.234 hours/ns, 15000.000 timesteps/s\n"
      "Loop time of 6.8625 on 1 procs for 10000 steps with 4221 atoms\n"
      "\n"
      "99.8% CPU use with 1 MPI tasks x 1 OpenMP threads\n";
  const reference::LoopTime t = reference::parse_loop_time(log);
  EXPECT_DOUBLE_EQ(t.seconds, 6.8625);
  EXPECT_EQ(t.processes, 1);
  EXPECT_EQ(t.steps, 10000);
  EXPECT_EQ(t.atoms, 4221);
  EXPECT_DOUBLE_EQ(t.particle_steps_per_second(), 4221.0 * 10000.0 / 6.8625);
}

TEST(LammpsLoopTime, ALogWithoutTimingIsAnError) {
  EXPECT_THROW(reference::parse_loop_time("ERROR: Lost atoms: original 4221 current 4220\n"),
               std::runtime_error);
  EXPECT_THROW(reference::parse_loop_time("Loop time of many on one proc\n"), std::runtime_error);
}

}  // namespace
}  // namespace orowan
