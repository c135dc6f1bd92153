#include "engine/farm/progress.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <string>

namespace orowan::engine {
namespace {

std::string duration_text(double seconds) {
  if (!(seconds < 1e9)) return "unknown";
  const long s = static_cast<long>(seconds + 0.5);
  if (s < 120) return fmt::format("{} s", s);
  if (s < 7200) return fmt::format("{} min", (s + 30) / 60);
  return fmt::format("{:.1f} h", seconds / 3600.0);
}

}  // namespace

Progress::Progress(std::chrono::seconds period) : period_(period) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - started_).count();
}

double Progress::throughput() const {
  const double elapsed = elapsed_seconds();
  return elapsed > 0.0 ? particle_steps_ / elapsed : 0.0;
}

void Progress::log(const RunCounts& counts, double remaining_particle_steps) {
  last_line_ = Clock::now();
  const double rate = throughput();
  const std::string eta = remaining_particle_steps <= 0.0 ? std::string("0 s")
                          : rate > 0.0 ? duration_text(remaining_particle_steps / rate)
                                       : std::string("unknown");
  spdlog::info(
      "runs: {} done, {} running, {} pending, {} failed; {:.3g} particle-steps/s; "
      "ETA {}",
      counts.done, counts.running, counts.pending, counts.failed, rate, eta);
}

void Progress::log_if_due(const RunCounts& counts, double remaining_particle_steps) {
  if (Clock::now() - last_line_ >= period_) log(counts, remaining_particle_steps);
}

}  // namespace orowan::engine
