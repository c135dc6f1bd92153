#pragma once
// Checkpoint files of running runs and the relaxed states shear runs start from.
//
// They live beside the store, in `<store>.checkpoints/`:
//   <run id>.h5           the latest checkpoint of a run in progress (removed once it is stored)
//   relaxed/<run id>.h5   the complete kernel state at the end of a relaxation, which every
//                         shear run of that relaxation restores (kept: a campaign extended
//                         later starts new shear runs from it)
// Each is a serial HDF5 file written atomically: into `<name>.<pid>.tmp`, fsync'ed, then renamed
// over the old one, so a kill at any moment leaves either the previous or the new file, never a
// torn one. A file damaged afterwards (lost blocks, a copy cut short, a flipped byte) is told
// when it is read, by the seal at its end (file_seal.hpp: a hash of every byte, checked before
// HDF5 parses the file) and by its format fields; the reader then moves it aside and the run
// starts again from its last good state (run_executor.hpp). A serial file closed and renamed by one
// rank is visible to a rank on another node that opens it afterwards (close-to-open consistency of
// NFS and parallel file systems), which independent MPI-IO writes into the shared store do not
// guarantee without a sync.
//
// Layout: attributes format = "orowan-checkpoint", format_version = 4, run_id, wall_seconds,
// restarts; /reals/<name> float64, /integers/<name> int64 and the string attributes of /texts
// (kernel::Checkpoint, stored exactly, so a restored run continues bit for bit; /texts is absent
// from files of kernel checkpoint formats before 3, kernel/checkpoint_format.hpp);
// /series/<observable> float64 (the records of a shear run so far); /snapshots/{step, strain, time}
// [snapshots] and /snapshots/<particle field> [snapshots x particles] (the snapshots so far,
// snapshot by snapshot; only in checkpoints of runs that take snapshots); then the 32-byte seal.
// Versions 3 (before the seal) and 2 (before snapshots, read as a checkpoint without snapshots)
// are read too.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/store/recorded_series.hpp"
#include "engine/store/snapshot_series.hpp"
#include "kernel/checkpoint.hpp"

namespace orowan::engine {

struct RunCheckpoint {
  std::string run_id;
  kernel::Checkpoint state;
  RecordedSeries series;      // shear runs: records up to the checkpoint step
  SnapshotSeries snapshots;   // shear runs with snapshots: those up to the checkpoint step
  double wall_seconds = 0.0;  // compute time spent on the run so far, over all jobs
  std::int64_t restarts = 0;  // times the run was resumed from a checkpoint
};

std::string checkpoint_directory(const std::string& store_path);  // "<store>.checkpoints"
std::string run_checkpoint_path(const std::string& directory, const std::string& run_id);
std::string relaxed_state_path(const std::string& directory, const std::string& run_id);

// A checkpoint file that cannot be used: it does not open, a check of its format fails, its
// seal is broken, or it belongs to another run. what() names the file and the cause.
struct DamagedCheckpoint : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes atomically (creating the directories it needs). A write the file system refuses
// throws StorageFault (engine/store/storage_fault.hpp) naming the file, the cause, the size
// and the free space, after removing the temporary file.
void write_checkpoint_file(const std::string& path, const RunCheckpoint& checkpoint);

// The checkpoint at `path`, or nothing if there is none. Throws DamagedCheckpoint if the file
// cannot be used as the checkpoint of `expected_run_id`.
std::optional<RunCheckpoint> read_checkpoint_file(const std::string& path,
                                                  const std::string& expected_run_id);

// Renames a damaged file to `<path>.damaged` (`.damaged.2`, ... if taken), keeping it for a
// look; returns the new name.
std::string move_aside(const std::string& path);

void remove_checkpoint_file(const std::string& path);

}  // namespace orowan::engine
