#pragma once
// The size of a store on disk before it is created, from the schema table
// (store/store_schema.hpp) and the shape of the plan: every dataset is allocated at creation
// with its full extent (relaxed and final states and snapshots at the largest run's particle
// count), so the file is this large from the start and does not grow while the campaign runs (only
// /results/reduced is added later).

#include <cstdint>

#include "engine/store/store.hpp"

namespace orowan::engine {

// Bytes of the datasets of a store of `shape` (HDF5's metadata adds a few hundred kB).
std::uint64_t expected_store_bytes(const StoreShape& shape);

}  // namespace orowan::engine
