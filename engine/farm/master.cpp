// The master's loop (farm.hpp). It never blocks in MPI: it probes, handles what arrived, hands
// out work, and sleeps for the poll interval when nothing happened, so it uses a few per mille
// of a core (Open MPI's blocking receives would busy-poll one).

#include <spdlog/spdlog.h>

#include <map>
#include <thread>
#include <vector>

#include "engine/farm/farm.hpp"
#include "engine/farm/messages.hpp"
#include "engine/farm/stop_signals.hpp"

namespace orowan::engine {
namespace {

using Clock = std::chrono::steady_clock;

struct BusyWorker {
  std::size_t run = 0;
  Clock::time_point last_heard;  // its assignment or its latest message
};

}  // namespace

FarmOutcome run_master(MPI_Comm communicator, Bookkeeper& bookkeeper, LockFile& lock,
                       const FarmSettings& settings) {
  int ranks = 1;
  MPI_Comm_size(communicator, &ranks);
  std::vector<int> idle;
  for (int worker = ranks - 1; worker >= 1; --worker) idle.push_back(worker);
  std::map<int, BusyWorker> busy;
  std::vector<int> lost;  // silent beyond the timeout: no message is sent to them any more
  bool stopping = false;
  bool interrupted = false;

  const auto stop_all = [&](const char* why) {
    if (stopping) return;
    stopping = true;
    spdlog::warn(
        "{}: every worker checkpoints its run and the campaign stops; run it again to "
        "resume",
        why);
    for (const auto& [worker, held] : busy)
      messages::send_signal(communicator, worker, messages::stop);
  };
  const auto release = [&](int worker) {
    busy.erase(worker);
    idle.push_back(worker);
  };

  while (true) {
    if (StopSignals::requested()) stop_all("stop signal received");

    bool handled = false;
    while (const std::optional<messages::Received> message =
               messages::probe(communicator, MPI_ANY_SOURCE)) {
      handled = true;
      if (const auto held = busy.find(message->source); held != busy.end())
        held->second.last_heard = Clock::now();
      if (message->tag == messages::checkpointed) {
        const messages::Checkpointed progress =
            messages::receive_checkpointed(communicator, message->source);
        bookkeeper.checkpointed(progress.run, progress.step);
      } else if (message->tag == messages::alive) {
        messages::receive_alive(communicator, message->source);
      } else if (message->tag == messages::fault) {
        const WorkerFault fault = messages::receive_fault(communicator, message->source);
        release(message->source);
        bookkeeper.fault(fault);
        if (fault.kind == FaultKind::resource) stop_all("a resource fault");
      } else if (message->tag == messages::report) {
        const RunReport report = messages::receive_report(communicator, message->source);
        release(message->source);
        bookkeeper.finish(report);
        if (report.outcome == RunOutcome::interrupted) {
          interrupted = true;
          stop_all("a worker was interrupted by a signal");
        } else if (settings.run_ended) {
          settings.run_ended(report);
        }
      } else {
        spdlog::error("master: unexpected message tag {} from rank {}", message->tag,
                      message->source);
        MPI_Abort(communicator, 1);
      }
    }

    if (settings.worker_timeout.count() > 0) {
      for (auto held = busy.begin(); held != busy.end();) {
        const auto silent = Clock::now() - held->second.last_heard;
        if (silent < settings.worker_timeout) {
          ++held;
          continue;
        }
        spdlog::error(
            "rank {} has sent nothing for {:.0f} s while computing run {} (stopped, hung or "
            "its node lost): the job is stopped and aborted",
            held->first, std::chrono::duration<double>(silent).count(),
            bookkeeper.run_id(held->second.run));
        lost.push_back(held->first);
        held = busy.erase(held);
        stop_all("a worker stopped answering");
      }
    }

    if (!stopping) {
      while (!idle.empty()) {
        const std::optional<std::size_t> run = bookkeeper.start_next();
        if (!run) break;
        const int worker = idle.back();
        idle.pop_back();
        busy[worker] = BusyWorker{.run = *run, .last_heard = Clock::now()};
        messages::send_assign(communicator, worker, *run);
        handled = true;
      }
    }
    // Every worker idle after handing out what was ready: done, stopped, or (a bug) stuck.
    if (busy.empty()) {
      if (!stopping && !bookkeeper.complete()) {
        spdlog::error(
            "master: runs are pending but none can start (their relaxations are "
            "neither done nor failed)");
      }
      break;
    }

    lock.heartbeat();
    bookkeeper.log_progress_if_due();
    if (!handled) std::this_thread::sleep_for(settings.poll_interval);
  }

  for (const int worker : idle) messages::send_signal(communicator, worker, messages::quit);
  bookkeeper.log_summary();
  if (!lost.empty()) return FarmOutcome::worker_lost;
  if (bookkeeper.resource_fault()) return FarmOutcome::resource_fault;
  return interrupted || (stopping && !bookkeeper.complete()) ? FarmOutcome::interrupted
                                                             : FarmOutcome::complete;
}

}  // namespace orowan::engine
