#include "engine/checkpoint/space_needed.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "engine/campaign/cost_model.hpp"
#include "engine/checkpoint/checkpoint_file.hpp"
#include "engine/store/storage_fault.hpp"
#include "engine/store/store.hpp"
#include "engine/store/store_size.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {
namespace {

// HDF5's metadata of a store beyond its datasets' bytes: object headers, attributes and
// dimension scales (measured: 72 kB for campaigns/tiny.yaml's 245 kB of data), counted with a
// margin.
constexpr std::uint64_t store_metadata_bytes = 128'000;

}  // namespace

std::uint64_t expected_checkpoint_bytes(const PlannedRun& run) {
  const auto particles =
      static_cast<std::uint64_t>(particle_count(run.scene.shape, run.scene.material));
  // Per particle: positions, velocities, spin, forces, torque and the positions at the last
  // neighbour build (10 float64), its group start in the list (int64). Per neighbour pair (at
  // most 4 per particle in the half list of a 2D crystal with its skin): shift, virial weight
  // and the tangential history (4 float64), both indices (2 int64).
  const std::uint64_t state = 8 * (11 * particles + 6 * 4 * particles);
  const std::uint64_t records = run.kind == RunKind::shear && run.record_interval > 0
                                    ? static_cast<std::uint64_t>(run.steps / run.record_interval)
                                    : 0;
  const std::uint64_t series = 8 * records * store_layout::observables.size();
  const std::uint64_t snapshots =
      static_cast<std::uint64_t>(snapshot_count(run)) * (8 * 6 * particles + 24);
  // HDF5 1.10 format: about 1 kB of metadata per dataset (60 at most) and the superblock.
  const std::uint64_t metadata = 64 * 1024;
  return state + series + snapshots + metadata;
}

SpaceNeeded space_needed(const RunPlan& plan, const std::string& store_path, bool new_store,
                         std::size_t workers) {
  SpaceNeeded needed;
  if (new_store) {
    const std::uint64_t data = expected_store_bytes(store_shape(plan));
    needed.store = data + data / 50 + store_metadata_bytes;
  }
  const std::string directory = checkpoint_directory(store_path);
  std::uint64_t largest = 0;
  std::size_t unfinished = 0;
  for (std::size_t run = 0; run < plan.runs.size(); ++run) {
    const PlannedRun& planned = plan.runs[run];
    largest = std::max(largest, expected_checkpoint_bytes(planned));
    if (planned.kind == RunKind::shear) {
      ++unfinished;
    } else if (!std::filesystem::exists(relaxed_state_path(directory, planned.id))) {
      needed.relaxed_states += expected_checkpoint_bytes(planned);
      ++needed.relaxed_state_count;
      ++unfinished;
    }
  }
  needed.runs_in_flight = std::min(std::max<std::size_t>(workers, 1), unfinished);
  needed.checkpoints = 2 * largest * needed.runs_in_flight;
  return needed;
}

std::optional<std::string> space_shortfall(const SpaceNeeded& needed,
                                           const std::string& store_path) {
  const std::optional<std::uint64_t> available = free_bytes(store_path);
  if (!available || *available >= needed.total()) return std::nullopt;
  return fmt::format(
      "not enough space for the store '{}' and its checkpoints: they need {} (the store {}, {} "
      "relaxed state(s) {}, the checkpoints of {} run(s) in flight {}), {} are free on its "
      "file system",
      store_path, byte_text(needed.total()), byte_text(needed.store), needed.relaxed_state_count,
      byte_text(needed.relaxed_states), needed.runs_in_flight, byte_text(needed.checkpoints),
      byte_text(*available));
}

}  // namespace orowan::engine
