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

FarmOutcome run_master(MPI_Comm communicator, Bookkeeper& bookkeeper, LockFile& lock,
                       const FarmSettings& settings) {
  int ranks = 1;
  MPI_Comm_size(communicator, &ranks);
  std::vector<int> idle;
  for (int worker = ranks - 1; worker >= 1; --worker) idle.push_back(worker);
  std::map<int, std::size_t> busy;  // worker -> run
  bool stopping = false;
  bool interrupted = false;

  const auto stop_all = [&](const char* why) {
    if (stopping) return;
    stopping = true;
    spdlog::warn(
        "{}: every worker checkpoints its run and the campaign stops; run it again to "
        "resume",
        why);
    for (const auto& [worker, run] : busy)
      messages::send_signal(communicator, worker, messages::stop);
  };

  while (true) {
    if (StopSignals::requested()) stop_all("stop signal received");

    bool handled = false;
    while (const std::optional<messages::Received> message =
               messages::probe(communicator, MPI_ANY_SOURCE)) {
      handled = true;
      if (message->tag == messages::checkpointed) {
        const messages::Checkpointed progress =
            messages::receive_checkpointed(communicator, message->source);
        bookkeeper.checkpointed(progress.run, progress.step);
      } else if (message->tag == messages::report) {
        const RunReport report = messages::receive_report(communicator, message->source);
        busy.erase(message->source);
        idle.push_back(message->source);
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

    if (!stopping) {
      while (!idle.empty()) {
        const std::optional<std::size_t> run = bookkeeper.start_next();
        if (!run) break;
        const int worker = idle.back();
        idle.pop_back();
        busy[worker] = *run;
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

  for (int worker = 1; worker < ranks; ++worker) {
    messages::send_signal(communicator, worker, messages::quit);
  }
  bookkeeper.log_summary();
  return interrupted || (stopping && !bookkeeper.complete()) ? FarmOutcome::interrupted
                                                             : FarmOutcome::complete;
}

}  // namespace orowan::engine
