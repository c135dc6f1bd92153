#pragma once
// The disk space a campaign will take beside what its file system already holds, checked by
// `orowan plan` and `orowan run` before they start, so that a store on too small a disk is
// refused at once, in one line, instead of failing at its first checkpoint.
//
// It is the store (allocated in full when it is created, store_size.hpp; nothing when it
// exists already), the relaxed state of every relaxation that has none yet (kept), and the
// checkpoints of the runs in flight, one per worker, counted twice: a checkpoint is written
// beside the previous one before it replaces it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {

// Bytes of the checkpoint file of `run` at its largest (at its last step: every record and
// snapshot), from the kernel's state per particle and per neighbour pair (kernel::Checkpoint)
// and HDF5's overhead; an upper bound within a factor of about 1.5 (tested).
std::uint64_t expected_checkpoint_bytes(const PlannedRun& run);

struct SpaceNeeded {
  std::uint64_t store = 0;
  std::uint64_t relaxed_states = 0;
  std::size_t relaxed_state_count = 0;
  std::uint64_t checkpoints = 0;
  std::size_t runs_in_flight = 0;
  std::uint64_t total() const { return store + relaxed_states + checkpoints; }
};

// For `plan` into `store_path` on `workers` workers; `new_store`: the store is to be created
// (or rebuilt by an extension).
SpaceNeeded space_needed(const RunPlan& plan, const std::string& store_path, bool new_store,
                         std::size_t workers);

// The one line refusing to start when the file system of `store_path` has less free space
// than `needed`, or nothing if it has enough (or cannot tell).
std::optional<std::string> space_shortfall(const SpaceNeeded& needed,
                                           const std::string& store_path);

}  // namespace orowan::engine
