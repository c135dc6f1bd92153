// GoogleTest main for engine tests that need MPI (the store is opened through MPI-IO even with
// one rank): MPI is initialised once for the whole binary (Open MPI singleton without mpirun).

#include <gtest/gtest.h>

#include "engine/mpi/environment.hpp"

int main(int argc, char** argv) {
  const orowan::mpi::Environment mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
