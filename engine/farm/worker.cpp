// A worker's loop (farm.hpp): wait for work without spinning, run it, report. Whatever a run
// throws is reported too (worker_fault.hpp), and the worker waits for work again: an exception
// must not leave this loop, since the store's close at the end is collective and the master
// would wait for this rank forever.

#include <spdlog/spdlog.h>

#include <chrono>

#include "engine/farm/farm.hpp"
#include "engine/farm/messages.hpp"
#include "engine/farm/run_performer.hpp"
#include "engine/farm/stop_signals.hpp"

namespace orowan::engine {
namespace {

constexpr int master = 0;
// Steps between two probes for the master's stop message while a run is computing (a probe
// costs about a microsecond; a step of the smallest crystal tens of microseconds).
constexpr long steps_per_probe = 16;

}  // namespace

void run_worker(MPI_Comm communicator, const Store& store, const RunPlan& plan,
                const FarmSettings& settings) {
  int rank = 0;
  MPI_Comm_rank(communicator, &rank);
  while (true) {
    const messages::Received message =
        messages::poll_for_message(communicator, master, settings.poll_interval);
    if (message.tag == messages::quit) {
      messages::receive_signal(communicator, messages::quit);
      return;
    }
    if (message.tag == messages::stop) {  // arrived after our run had ended: nothing to stop
      messages::receive_signal(communicator, messages::stop);
      continue;
    }
    const std::size_t run = messages::receive_assign(communicator);
    long steps_since_probe = 0;
    bool stop_received = false;
    auto last_sent = std::chrono::steady_clock::now();
    const RunHooks hooks{.stop_requested =
                             [&] {
                               if (StopSignals::requested() || stop_received) return true;
                               if (++steps_since_probe < steps_per_probe) return false;
                               steps_since_probe = 0;
                               if (const auto now = std::chrono::steady_clock::now();
                                   now - last_sent >= settings.heartbeat_interval) {
                                 messages::send_alive(communicator, run);
                                 last_sent = now;
                               }
                               const std::optional<messages::Received> waiting =
                                   messages::probe(communicator, master);
                               if (waiting && waiting->tag == messages::stop) {
                                 messages::receive_signal(communicator, messages::stop);
                                 stop_received = true;
                               }
                               return stop_received;
                             },
                         .checkpoint_written =
                             [&](long step) {
                               messages::send_checkpointed(communicator, run, step);
                               last_sent = std::chrono::steady_clock::now();
                             },
                         .instruments = settings.instruments};
    try {
      const RunReport report =
          perform_run(store, plan, run, settings.checkpoint_directory, hooks, rank);
      messages::send_report(communicator, report);
    } catch (...) {
      messages::send_fault(communicator, current_fault(run));
    }
  }
}

}  // namespace orowan::engine
