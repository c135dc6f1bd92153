#pragma once
// SIGTERM, SIGINT and SIGUSR1 ask the campaign to stop: every worker checkpoints at its next
// step and the campaign exits cleanly (`orowan run` exit code 3); run it again to resume.
// SIGUSR1 is what Slurm sends before a job's time limit (`--signal=B:USR1@T`, forwarded to
// mpirun, which passes SIGUSR1 and SIGTERM on to every rank). A second SIGINT (Ctrl-C twice)
// kills at once, as usual.
//
// A signal handler can only set a flag of static storage, so this is the engine's one
// process-wide state; the object installs the handlers and restores the previous ones.

#include <csignal>

namespace orowan::engine {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  static bool requested();
  // The signal that asked (0 if none, or if asked through request()).
  static int signal_number();
  // Asks for a stop from inside the program (a message of the master, tests).
  static void request();
  // Forgets a request (a new campaign in the same process: tests).
  static void clear();

 private:
  struct sigaction previous_term_ {
  }, previous_int_{}, previous_usr1_{};
};

}  // namespace orowan::engine
