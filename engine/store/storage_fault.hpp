#pragma once
// A write that the file system refused: full, over quota, read-only, or failing. Such a fault
// is not the run's: the run is kept where it was (its last checkpoint) and the campaign stops,
// so that it can be resumed once the space is there (`orowan run` exit code 5).
//
// what() is the one line the user sees: what could not be written, why, how much it needed
// and how much was free, e.g. "cannot write the checkpoint 'x.h5.checkpoints/ab.h5' of run ab:
// No space left on device; it needs 212 kB, 36 kB are free on its file system".

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace orowan::engine {

struct StorageFault : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bytes an unprivileged process may still write on the file system holding `path` (or, if it
// does not exist yet, its nearest existing parent directory); nothing if that cannot be told.
std::optional<std::uint64_t> free_bytes(const std::string& path);

// "212 kB", "16.1 MB", "4.7 GB".
std::string byte_text(std::uint64_t bytes);

// The StorageFault for a failed write of `what` (e.g. "the checkpoint 'P' of run R") that
// needed `needed_bytes`, caused by `cause` (the system's or HDF5's message).
StorageFault storage_fault(const std::string& what, const std::string& path,
                           std::uint64_t needed_bytes, const std::string& cause);

// Whether errno `code` says the storage cannot take a write (no space, quota, read-only file
// system, an I/O error, the place gone), rather than that the data are wrong.
bool is_storage_errno(int code);

}  // namespace orowan::engine
