#pragma once
// Which build of orowan wrote a store, and the rule for continuing it with another one.
//
// A resumed run continues bit for bit only with the kernel that began it, so resuming or
// extending a store whose /provenance git_commit differs from this build's is refused unless
// asked for (`orowan run --allow-other-build`); a forced continuation is recorded in
// /provenance (attribute `continued_by`: one line per continuation by another build; an
// extension copies the old runs into a new store, which records it the same way).

#include <mpi.h>

#include <string>

#include "hdf5/file.hpp"

namespace orowan::engine {

// The git commit of this build ("unknown" outside a git checkout).
std::string this_build_commit();

// The git commit recorded in the store's /provenance; empty if the store predates it.
std::string store_build_commit(const hdf5::File& file);

// Empty if this build may continue the store; otherwise the refusal, naming both builds and
// how to proceed.
std::string other_build_refusal(const std::string& store_path, const std::string& store_commit);

// Appends "<previous commit> continued by <this commit> at <utc>" to /provenance
// `continued_by`. Collective through MPI-IO (every rank writes rank 0's value).
void record_continuation(MPI_Comm communicator, const hdf5::File& file,
                         const std::string& previous_commit);

}  // namespace orowan::engine
