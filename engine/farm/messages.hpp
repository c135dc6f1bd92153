#pragma once
// The master/worker protocol (on the engine's own duplicate of MPI_COMM_WORLD).
//
//   master -> worker   assign (run index)       start this run
//                      stop                      checkpoint the run at the next step, report
//                      quit                      no more work: leave the loop
//   worker -> master   checkpointed (run, step)  a periodic checkpoint was written
//                      report (WireReport)       the run ended, failed or was interrupted
//                      fault (run, kind, cause)  the run threw (worker_fault.hpp): the worker
//                                                is idle again and the master decides
//                      alive (run)               heartbeat while a run computes, every
//                                                heartbeat interval (FarmSettings)
//
// Messages are small (eager sends: MPI_Send returns at once). Nobody waits in a blocking
// receive: Open MPI's blocking receives busy-poll a core, so both sides poll with MPI_Iprobe
// and sleep between polls (poll_for_message).

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <optional>

#include "engine/farm/run_report.hpp"
#include "engine/farm/worker_fault.hpp"

namespace orowan::engine::messages {

enum Tag : int {
  assign = 1,
  stop = 2,
  quit = 3,
  checkpointed = 11,
  report = 12,
  fault = 13,
  alive = 14
};

struct Received {
  int source = 0;
  int tag = 0;
};

// A message waiting from `source` (MPI_ANY_SOURCE) with any tag, without receiving it.
std::optional<Received> probe(MPI_Comm communicator, int source);
// Waits (probe, then sleep `interval`) until a message from `source` is waiting.
Received poll_for_message(MPI_Comm communicator, int source, std::chrono::milliseconds interval);

void send_assign(MPI_Comm communicator, int worker, std::size_t run);
std::size_t receive_assign(MPI_Comm communicator);
void send_signal(MPI_Comm communicator, int worker, Tag tag);  // stop or quit: no payload
void receive_signal(MPI_Comm communicator, Tag tag);

void send_checkpointed(MPI_Comm communicator, std::size_t run, long step);
struct Checkpointed {
  std::size_t run = 0;
  long step = 0;
};
Checkpointed receive_checkpointed(MPI_Comm communicator, int worker);

void send_report(MPI_Comm communicator, const RunReport& report);
RunReport receive_report(MPI_Comm communicator, int worker);

void send_fault(MPI_Comm communicator, const WorkerFault& fault);
WorkerFault receive_fault(MPI_Comm communicator, int worker);

void send_alive(MPI_Comm communicator, std::size_t run);
void receive_alive(MPI_Comm communicator, int worker);

}  // namespace orowan::engine::messages
