#include "engine/store/snapshot_series.hpp"

#include <utility>

namespace orowan::engine {

void SnapshotSeries::append(std::int64_t snapshot_step, double snapshot_strain,
                            double snapshot_time, ParticleState state) {
  step.push_back(snapshot_step);
  strain.push_back(snapshot_strain);
  time.push_back(snapshot_time);
  states.push_back(std::move(state));
}

bool is_snapshot_step(long snapshot_interval, long step) {
  return snapshot_interval > 0 && step > 0 && step % snapshot_interval == 0;
}

std::size_t planned_snapshot_count(long snapshot_interval, long steps) {
  if (snapshot_interval <= 0 || steps <= 0) return 0;
  return static_cast<std::size_t>(steps / snapshot_interval);
}

}  // namespace orowan::engine
