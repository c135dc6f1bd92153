// GoogleTest main for tests that write stores through the engine (MPI singleton, one rank).

#include <gtest/gtest.h>

#include "engine/mpi/environment.hpp"

int main(int argc, char** argv) {
  const orowan::mpi::Environment mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
