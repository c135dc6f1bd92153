#pragma once
// Removing an object from a store (the HDF5 wrappers of engine/hdf5 create and open only).
// Used to replace /results/reduced when a store is reduced again; HDF5 does not reclaim the
// space of the removed datasets (h5repack does), which for a reduced table is small.

#include <string>

#include "hdf5/object.hpp"

namespace orowan::hdf5 {

// Unlinks `path` (relative to `location`) if it exists; throws hdf5::Error if that fails.
void remove_if_exists(const hdf5::Object& location, const std::string& path);

}  // namespace orowan::hdf5
