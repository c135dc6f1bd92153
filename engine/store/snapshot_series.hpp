#pragma once
// The configurations a shear run keeps while it shears (protocol.snapshot_interval): snapshot k
// is the whole particle state at shear step (k + 1) snapshot_interval, k = 0, 1, ... while that
// step is reached, so a run of `steps` steps ends with floor(steps / snapshot_interval)
// snapshots (fewer if it fails or stops early). snapshot_interval is a multiple of
// record_interval, so every snapshot falls on a recorded step.
//
// Like the recorded series they stay in memory until the run ends, carried by its checkpoints,
// and are written to the store once with its other results (snapshot_table.hpp), so the store
// never holds part of a run's snapshots. The price: 48 bytes per particle and snapshot in
// memory, and every checkpoint rewrites the snapshots taken so far.

#include <cstdint>
#include <vector>

#include "engine/store/particle_state.hpp"

namespace orowan::engine {

struct SnapshotSeries {
  std::vector<std::int64_t> step;     // shear steps of the snapshots
  std::vector<double> strain;         // shear strain at each (the series' strain at that step)
  std::vector<double> time;           // step dt since the shear began [s]
  std::vector<ParticleState> states;  // the configurations, in the kernel's index order

  std::size_t size() const { return step.size(); }
  void append(std::int64_t snapshot_step, double snapshot_strain, double snapshot_time,
              ParticleState state);
};

// Whether shear step `step` takes a snapshot (interval 0: no snapshots).
bool is_snapshot_step(long snapshot_interval, long step);

// Snapshots of a run of `steps` shear steps that runs to its end.
std::size_t planned_snapshot_count(long snapshot_interval, long steps);

}  // namespace orowan::engine
