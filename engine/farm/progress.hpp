#pragma once
// Progress of a campaign through spdlog: runs done/running/pending/failed, throughput
// (particle-steps per second computed by this job, all ranks together) and the ETA of the
// remaining particle-steps at that throughput.

#include <chrono>
#include <cstddef>

#include "engine/farm/scheduler.hpp"

namespace orowan::engine {

class Progress {
 public:
  explicit Progress(std::chrono::seconds period = std::chrono::seconds(30));

  void add_particle_steps(double particle_steps) { particle_steps_ += particle_steps; }
  // Logs now.
  void log(const RunCounts& counts, double remaining_particle_steps);
  // Logs if `period` has passed since the last line.
  void log_if_due(const RunCounts& counts, double remaining_particle_steps);
  double elapsed_seconds() const;
  double throughput() const;  // particle-steps per second of this job

 private:
  using Clock = std::chrono::steady_clock;
  std::chrono::seconds period_;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_line_ = Clock::now();
  double particle_steps_ = 0.0;
};

}  // namespace orowan::engine
