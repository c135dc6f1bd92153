#include "engine/farm/stop_signals.hpp"

#include <atomic>

namespace orowan::engine {
namespace {

volatile std::sig_atomic_t stop_flag = 0;
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int signal) {
  stop_flag = 1;
  stop_signal = signal;
}

void install(int signal, int flags, struct sigaction& previous) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = flags;
  sigaction(signal, &action, &previous);
}

}  // namespace

StopSignals::StopSignals() {
  install(SIGTERM, SA_RESTART, previous_term_);
  install(SIGUSR1, SA_RESTART, previous_usr1_);
  install(SIGINT, SA_RESTART | SA_RESETHAND, previous_int_);  // the second Ctrl-C kills
}

StopSignals::~StopSignals() {
  sigaction(SIGTERM, &previous_term_, nullptr);
  sigaction(SIGUSR1, &previous_usr1_, nullptr);
  sigaction(SIGINT, &previous_int_, nullptr);
}

bool StopSignals::requested() {
  return stop_flag != 0;
}
int StopSignals::signal_number() {
  return stop_signal;
}
void StopSignals::request() {
  stop_flag = 1;
}
void StopSignals::clear() {
  stop_flag = 0;
  stop_signal = 0;
}

}  // namespace orowan::engine
