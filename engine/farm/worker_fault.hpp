#pragma once
// An error in a run that is not the run's own ending: an exception thrown while a worker held
// it (HDF5, the file system, memory). The worker reports it to the master (messages.hpp) and
// waits for work again, so no rank is ever left waiting for a worker that stopped working. The
// master decides (Bookkeeper::fault):
//   resource  the storage or the machine refused (disk full, quota, read-only, I/O error, out
//             of memory): the run is kept as it was at its last checkpoint, to be retried on
//             resume, and the campaign stops (`orowan run` exit code 5);
//   data      anything else, which a retry would meet again: the run is marked failed with the
//             cause as its reason, and the campaign goes on.

#include <cstddef>
#include <cstdint>
#include <string>

namespace orowan::engine {

enum class FaultKind : std::int8_t { resource = 0, data = 1 };

struct WorkerFault {
  std::size_t run = 0;
  FaultKind kind = FaultKind::data;
  std::string cause;  // one line: what failed and why
};

// The fault of the exception being handled; call it inside a catch block.
WorkerFault current_fault(std::size_t run);

}  // namespace orowan::engine
