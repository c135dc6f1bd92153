#pragma once
// HDF5 dimension scales (the high-level H5DS API of libhdf5_hl): a 1-D dataset that names and
// labels one dimension of other datasets, which netCDF-4 readers and xarray show as a named
// dimension with that dataset as its coordinate. In a file opened through MPI-IO these are
// metadata changes: every rank must make the same calls.

#include <string>

#include "hdf5/dataset.hpp"

namespace orowan::hdf5 {

// Marks `scale` as the dimension scale called `name`.
void make_dimension_scale(const Dataset& scale, const std::string& name);

// Attaches `scale` to dimension `dimension` (0 = rows) of `data`.
void attach_dimension_scale(const Dataset& data, const Dataset& scale, unsigned dimension);

// Whether `data`'s dimension `dimension` has a scale attached.
bool has_dimension_scale(const Dataset& data, unsigned dimension);

}  // namespace orowan::hdf5
