#pragma once
// Datasets of the store made from their store_schema entries: created with the entry's type
// and fill value, and labelled with its `units`, `long_name` and `description` attributes.
// Collective in a file opened through MPI-IO (every rank makes the same calls).

#include <cstdint>
#include <span>
#include <string>

#include "hdf5/dataset.hpp"
#include "hdf5/dimension_scale.hpp"
#include "store/store_schema.hpp"

namespace orowan::engine {

// `entry` as a column of `rows` (dimensions = {rows}), a matrix (dimensions = {rows, columns})
// or, for numbers, a block of rank 3 (dimensions = {rows, columns, depth}) in `group`.
hdf5::Dataset create_schema_dataset(const hdf5::Object& group, const store_schema::Dataset& entry,
                                    const hdf5::Dimensions& dimensions);

// Writes the schema attributes of `entry` on `dataset`: units, long_name, description and, for
// a column of codes, flag_values and flag_meanings.
void write_schema_attributes(const hdf5::Object& dataset, const store_schema::Dataset& entry);

// A dimension scale (1-D int64, `entry.name` in `group`) of `size` entries; its values are
// written by one rank (write_scale_values) after every rank has created it.
hdf5::Dataset create_dimension_scale(const hdf5::Object& group, const store_schema::Dataset& entry,
                                     hsize_t size);

// Values first, first + 1, ...: a scale of row or column indices.
void write_scale_values(const hdf5::Dataset& scale, std::int64_t first);

}  // namespace orowan::engine
