#pragma once
// The store: one HDF5 file per campaign (schema: docs/store.md, names: store_layout.hpp).
//
// Created collectively by all ranks with every dataset up front (contiguous, allocated at
// creation), so that afterwards ranks write their own rows independently and no metadata
// changes while runs are in flight; flushed right after creation, because a file killed before
// its first flush has no superblock and cannot be opened. Raw-data writes go straight to the
// file (no HDF5 cache), so a kill -9 loses nothing written before it.
//
// The same class reads a store serially (`orowan status`, tests, extension): open_serial never
// takes HDF5's file lock, so it reads a store that a campaign is writing.

#include <mpi.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/store/run_table.hpp"
#include "engine/store/series_table.hpp"
#include "engine/store/snapshot_table.hpp"
#include "engine/store/state_table.hpp"
#include "hdf5/file.hpp"

namespace orowan::engine {

// A store that cannot be used: not an orowan store, unreadable, or of another format version.
struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Sizes of the store's datasets, from the plan.
struct StoreShape {
  std::size_t relaxations = 0;
  std::size_t shear_runs = 0;
  std::size_t records = 0;        // recorded rows per shear run
  std::size_t max_particles = 0;  // particle_count of the largest run
  std::size_t snapshots = 0;      // snapshots per shear run (0: the store keeps none)
  std::size_t runs() const { return relaxations + shear_runs; }
};
StoreShape store_shape(const RunPlan& plan);

// Recorded rows of a shear run: its recording steps are the multiples of record_interval.
std::size_t record_count(const PlannedRun& run);
// Snapshots of a shear run that runs to its end (snapshot_series.hpp).
std::size_t snapshot_count(const PlannedRun& run);

class Store {
 public:
  // Collective over `communicator`: creates `path` (replacing any file there), writes the
  // campaign text, its identity, the run parameters and the provenance, and flushes.
  static Store create(MPI_Comm communicator, const std::string& path, const Campaign& campaign,
                      const RunPlan& plan);
  // Collective over `communicator`: opens an existing store for writing.
  static Store open(MPI_Comm communicator, const std::string& path);
  // One process, no HDF5 file lock (HDF5_USE_FILE_LOCKING=FALSE semantics).
  static Store open_serial(const std::string& path,
                           hdf5::File::Mode mode = hdf5::File::Mode::read_only);

  Store(Store&&) = default;
  Store& operator=(Store&&) = default;
  ~Store();

  const std::string& path() const { return file_.file_path(); }
  const StoreShape& shape() const { return shape_; }
  const RunTable& runs() const { return *runs_; }
  const SeriesTable& series() const { return *series_; }
  const StateTable& relaxed() const { return *relaxed_; }
  const StateTable& final_states() const { return *final_; }
  // Only in stores of campaigns with protocol.snapshot_interval (shape().snapshots > 0).
  bool has_snapshots() const { return snapshots_.has_value(); }
  const SnapshotTable& snapshots() const { return snapshots_.value(); }
  const hdf5::File& file() const { return file_; }

  std::string campaign_name() const;
  std::string campaign_hash() const;
  std::string campaign_yaml() const;
  std::string mpi_io_layer() const;

  // Collective through MPI-IO (every rank of the communicator must call it).
  void flush() const { file_.flush(); }
  // Collective through MPI-IO; the destructor closes too, silently.
  void close();

 private:
  Store() = default;
  void open_tables();

  hdf5::File file_;  // declared first: closed after every dataset of the tables
  StoreShape shape_;
  std::optional<RunTable> runs_;
  std::optional<SeriesTable> series_;
  std::optional<StateTable> relaxed_;
  std::optional<StateTable> final_;
  std::optional<SnapshotTable> snapshots_;
};

}  // namespace orowan::engine
