#pragma once
// MPI for the lifetime of the object: initialised on construction (unless something else did
// it already), finalised on destruction if this object initialised it.
//
// Started without mpirun, Open MPI runs as a singleton: one rank, MPI_COMM_WORLD of size 1,
// so the same binary runs a campaign serially.

namespace orowan::mpi {

class Environment {
 public:
  Environment(int& argc, char**& argv);
  Environment();  // for callers without argc/argv (MPI_Init with null arguments)
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  // Stops every rank of MPI_COMM_WORLD with `code` (for errors one rank cannot share).
  [[noreturn]] static void abort(int code);

 private:
  bool initialized_here_ = false;
};

}  // namespace orowan::mpi
