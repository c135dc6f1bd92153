#pragma once
// Whether a command can write the file it is asked to write, checked before it does any work:
// a store or time-series path in a missing or read-only directory is bad input to report in
// one line at once, not an HDF5 error after a whole simulation, nor an MPI_Abort of a campaign.

#include <optional>
#include <string>

namespace orowan::app {

// Why `path` cannot be created or rewritten, e.g. "the directory '/nonexistent/dir' does not
// exist", or nothing if it can (as far as permissions tell; a full disk shows only later).
std::optional<std::string> unwritable_file_reason(const std::string& path);

// Also for `orowan run`: the store, its lock `<store>.lock` and its checkpoint directory
// `<store>.checkpoints/` beside it.
std::optional<std::string> unwritable_store_reason(const std::string& store_path);

// Whether the store, its directory or its checkpoint directory is on a read-only file system
// (a resource fault, exit code 5, rather than bad input; root's access() reports it too),
// e.g. "the directory 'd' is on a read-only file system", or nothing.
std::optional<std::string> read_only_store_reason(const std::string& store_path);

}  // namespace orowan::app
