#pragma once
// /results/snapshots (only in stores of campaigns with protocol.snapshot_interval): the
// snapshots of every shear run (snapshot_series.hpp).
//   step int64, strain and time float64: [shear runs, snapshots]
//   x, y, vx, vy, omega float64 and contacts int64: [shear runs, snapshots, max particles]
// (dimension scales `run`, `snapshot`, `particle`). Row = shear index, as in /results/series;
// snapshot k of a row is the run's k-th; what a run did not take stays at the fill values
// (step -1, NaN, contacts -1), so a run's snapshot count is the number of steps >= 0. A worker
// writes the row of the run it holds, once, when the run ends.

#include <array>
#include <cstddef>
#include <string>

#include "engine/store/snapshot_series.hpp"
#include "hdf5/dataset.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

class SnapshotTable {
 public:
  static SnapshotTable create(const hdf5::Object& file, std::size_t shear_runs,
                              std::size_t snapshots, std::size_t max_particles);
  static SnapshotTable open(const hdf5::Object& file);
  // Whether `file` holds snapshots (stores of campaigns without them do not).
  static bool exists(const hdf5::Object& file);
  // The values of the scales `run` (run rows from `relaxations`), `snapshot` and `particle`;
  // one rank writes them once, after create.
  static void write_scales(const hdf5::Object& file, std::size_t relaxations);

  std::size_t snapshot_capacity() const;  // snapshots per run
  std::size_t particle_capacity() const;
  void write(std::size_t shear_row, const SnapshotSeries& snapshots) const;
  // The snapshots a run took (those whose step is >= 0), each of `particles` particles.
  SnapshotSeries read(std::size_t shear_row, std::size_t particles) const;
  std::size_t count(std::size_t shear_row) const;

 private:
  std::array<hdf5::Dataset, store_schema::snapshot_times.size()> times_;  // step, strain, time
  std::array<hdf5::Dataset, store_layout::particle_fields.size()> fields_;
  hdf5::Dataset contacts_;
};

}  // namespace orowan::engine
