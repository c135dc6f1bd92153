#pragma once
// HDF5 datasets of numbers or fixed-length strings: whole reads and writes, and writes of a
// block of rows (hyperslabs), which is how ranks fill their own rows of a shared store.
//
// A "row" is an index of the first dimension: one element of a 1-D column, one row of a 2-D
// matrix. `transfer` is a data transfer property list (hdf5::mpi_transfer for files opened
// through MPI-IO; H5P_DEFAULT means independent I/O there, and is the only choice for serial
// files).

#include <hdf5.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hdf5/dataspace.hpp"
#include "hdf5/datatype.hpp"
#include "hdf5/object.hpp"
#include "hdf5/property_list.hpp"

namespace orowan::hdf5 {

class Dataset : public Object {
 public:
  // Creates `name` (relative to `location`, intermediate groups created) of file type `type`;
  // empty `dimensions` make a scalar.
  static Dataset create(const Object& location, const std::string& name, hid_t type,
                        const Dimensions& dimensions, const PropertyList& creation);
  static Dataset open(const Object& location, const std::string& name);

  Dataset() = default;
  Dimensions dimensions() const;
  hsize_t row_count() const { return dimensions().at(0); }
  // Elements per row (product of all dimensions but the first; 1 for a column).
  hsize_t row_size() const;
  Handle file_type() const;

  template <class T>
  void write(std::span<const T> values, hid_t transfer = H5P_DEFAULT) const {
    write_bytes(native_type<T>(), values.size(), values.data(), transfer);
  }
  template <class T>
  std::vector<T> read(hid_t transfer = H5P_DEFAULT) const {
    std::vector<T> values(static_cast<std::size_t>(element_count()));
    read_bytes(native_type<T>(), values.size(), values.data(), transfer);
    return values;
  }

  // Rows [first_row, first_row + values.size() / row_size()).
  template <class T>
  void write_rows(hsize_t first_row, std::span<const T> values,
                  hid_t transfer = H5P_DEFAULT) const {
    write_rows_bytes(native_type<T>(), first_row, values.size(), values.data(), transfer);
  }
  template <class T>
  std::vector<T> read_rows(hsize_t first_row, hsize_t rows, hid_t transfer = H5P_DEFAULT) const {
    std::vector<T> values(static_cast<std::size_t>(rows * row_size()));
    read_rows_bytes(native_type<T>(), first_row, rows, values.data(), transfer);
    return values;
  }
  // One element of a column, or entries [first_column, first_column + values.size()) of one
  // row of a matrix.
  template <class T>
  void write_row_part(hsize_t row, hsize_t first_column, std::span<const T> values,
                      hid_t transfer = H5P_DEFAULT) const {
    write_row_part_bytes(native_type<T>(), row, first_column, values.size(), values.data(),
                         transfer);
  }

  // Fixed-length string columns (1-D) and scalars. Longer strings are cut to the width.
  void write_strings(hsize_t first_row, const std::vector<std::string>& values,
                     hid_t transfer = H5P_DEFAULT) const;
  std::vector<std::string> read_strings(hid_t transfer = H5P_DEFAULT) const;
  void write_string(const std::string& value, hid_t transfer = H5P_DEFAULT) const;
  std::string read_string(hid_t transfer = H5P_DEFAULT) const;

 private:
  using Object::Object;
  hsize_t element_count() const;
  void write_bytes(hid_t memory_type, std::size_t count, const void* data, hid_t transfer) const;
  void read_bytes(hid_t memory_type, std::size_t count, void* data, hid_t transfer) const;
  void write_rows_bytes(hid_t memory_type, hsize_t first_row, std::size_t count, const void* data,
                        hid_t transfer) const;
  void read_rows_bytes(hid_t memory_type, hsize_t first_row, hsize_t rows, void* data,
                       hid_t transfer) const;
  void write_row_part_bytes(hid_t memory_type, hsize_t row, hsize_t first_column, std::size_t count,
                            const void* data, hid_t transfer) const;
};

// Convenience creators, all contiguous and allocated up front (property_list.hpp).
// A column of `rows` numbers, filled with `fill`.
template <class T>
Dataset create_column(const Object& location, const std::string& name, hsize_t rows, T fill) {
  return Dataset::create(location, name, native_type<T>(), {rows},
                         contiguous_dataset_creation(native_type<T>(), &fill));
}
// A rows x columns matrix of numbers, filled with `fill`.
template <class T>
Dataset create_matrix(const Object& location, const std::string& name, hsize_t rows,
                      hsize_t columns, T fill) {
  return Dataset::create(location, name, native_type<T>(), {rows, columns},
                         contiguous_dataset_creation(native_type<T>(), &fill));
}
// A column of `rows` fixed-length strings of `width` bytes, empty.
Dataset create_string_column(const Object& location, const std::string& name, hsize_t rows,
                             std::size_t width);
// A scalar string of exactly the length of `value` (the caller writes it).
Dataset create_string_scalar(const Object& location, const std::string& name, std::size_t length);

// Whole 1-D datasets in one call, for serial files (checkpoints, tests, the reducer).
template <class T>
void write_vector(const Object& location, const std::string& name, std::span<const T> values) {
  const Dataset dataset = Dataset::create(location, name, native_type<T>(), {values.size()},
                                          contiguous_dataset_creation());
  dataset.write(values);
}
template <class T>
std::vector<T> read_vector(const Object& location, const std::string& name) {
  return Dataset::open(location, name).read<T>();
}

}  // namespace orowan::hdf5
