#include "hdf5/dataset.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <numeric>

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

Dataset Dataset::create(const Object& location, const std::string& name, hid_t type,
                        const Dimensions& dimensions, const PropertyList& creation) {
  PropertyList link_creation(H5P_LINK_CREATE);
  check_status(H5Pset_create_intermediate_group(link_creation.id(), 1),
               "allow intermediate groups");
  const Dataspace space = dimensions.empty() ? Dataspace::scalar() : Dataspace::simple(dimensions);
  const hid_t id = H5Dcreate2(location.id(), name.c_str(), type, space.id(), link_creation.id(),
                              creation.id(), H5P_DEFAULT);
  return Dataset(Handle(check_id(id, fmt::format("create dataset '{}'", name)), H5Dclose));
}

Dataset Dataset::open(const Object& location, const std::string& name) {
  const hid_t id = H5Dopen2(location.id(), name.c_str(), H5P_DEFAULT);
  return Dataset(Handle(check_id(id, fmt::format("open dataset '{}'", name)), H5Dclose));
}

Dimensions Dataset::dimensions() const {
  return Dataspace::adopt(H5Dget_space(id())).dimensions();
}

hsize_t Dataset::element_count() const {
  return Dataspace::adopt(H5Dget_space(id())).element_count();
}

hsize_t Dataset::row_size() const {
  const Dimensions dims = dimensions();
  return std::accumulate(dims.begin() + 1, dims.end(), hsize_t{1}, std::multiplies<>());
}

Handle Dataset::file_type() const {
  return Handle(check_id(H5Dget_type(id()), "get a dataset's type"), H5Tclose);
}

void Dataset::write_bytes(hid_t memory_type, std::size_t count, const void* data,
                          hid_t transfer) const {
  if (count != element_count()) {
    throw Error(fmt::format("HDF5: writing {} values into '{}' of {} elements", count, path(),
                            element_count()));
  }
  check_status(H5Dwrite(id(), memory_type, H5S_ALL, H5S_ALL, transfer, data),
               fmt::format("write dataset '{}'", path()));
}

void Dataset::read_bytes(hid_t memory_type, std::size_t, void* data, hid_t transfer) const {
  check_status(H5Dread(id(), memory_type, H5S_ALL, H5S_ALL, transfer, data),
               fmt::format("read dataset '{}'", path()));
}

namespace {

// The file-side selection of rows [first_row, first_row + rows) of `dims`.
Dataspace select_rows(hid_t dataset, const Dimensions& dims, hsize_t first_row, hsize_t rows) {
  Dataspace file_space = Dataspace::adopt(H5Dget_space(dataset));
  Dimensions start(dims.size(), 0), count = dims;
  start[0] = first_row;
  count[0] = rows;
  file_space.select_block(start, count);
  return file_space;
}

}  // namespace

void Dataset::write_rows_bytes(hid_t memory_type, hsize_t first_row, std::size_t count,
                               const void* data, hid_t transfer) const {
  const Dimensions dims = dimensions();
  const hsize_t per_row = row_size();
  if (count % per_row != 0 || first_row + count / per_row > dims.at(0)) {
    throw Error(fmt::format("HDF5: {} values from row {} do not fit rows of {} in '{}' ({} rows)",
                            count, first_row, per_row, path(), dims.at(0)));
  }
  const hsize_t rows = count / per_row;
  const Dataspace file_space = select_rows(id(), dims, first_row, rows);
  const Dataspace memory_space = Dataspace::simple({static_cast<hsize_t>(count)});
  check_status(H5Dwrite(id(), memory_type, memory_space.id(), file_space.id(), transfer, data),
               fmt::format("write rows {}..{} of '{}'", first_row, first_row + rows, path()));
}

void Dataset::read_rows_bytes(hid_t memory_type, hsize_t first_row, hsize_t rows, void* data,
                              hid_t transfer) const {
  const Dimensions dims = dimensions();
  if (first_row + rows > dims.at(0)) {
    throw Error(fmt::format("HDF5: rows {}..{} beyond the {} rows of '{}'", first_row,
                            first_row + rows, dims.at(0), path()));
  }
  const Dataspace file_space = select_rows(id(), dims, first_row, rows);
  const Dataspace memory_space = Dataspace::simple({rows * row_size()});
  check_status(H5Dread(id(), memory_type, memory_space.id(), file_space.id(), transfer, data),
               fmt::format("read rows {}..{} of '{}'", first_row, first_row + rows, path()));
}

void Dataset::write_row_part_bytes(hid_t memory_type, hsize_t row, hsize_t first_column,
                                   std::size_t count, const void* data, hid_t transfer) const {
  const Dimensions dims = dimensions();
  if (dims.size() > 2 || row >= dims.at(0) ||
      (dims.size() == 2 && first_column + count > dims[1]) || (dims.size() == 1 && count != 1)) {
    throw Error(fmt::format("HDF5: {} values at row {} column {} do not fit '{}'", count, row,
                            first_column, path()));
  }
  Dataspace file_space = Dataspace::adopt(H5Dget_space(id()));
  if (dims.size() == 1) {
    file_space.select_block({row}, {1});
  } else {
    file_space.select_block({row, first_column}, {1, static_cast<hsize_t>(count)});
  }
  const Dataspace memory_space = Dataspace::simple({static_cast<hsize_t>(count)});
  check_status(H5Dwrite(id(), memory_type, memory_space.id(), file_space.id(), transfer, data),
               fmt::format("write row {} of '{}'", row, path()));
}

void Dataset::write_strings(hsize_t first_row, const std::vector<std::string>& values,
                            hid_t transfer) const {
  const Handle type = file_type();
  const std::size_t width = fixed_string_length(type.id());
  std::vector<char> buffer(values.size() * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::memcpy(buffer.data() + i * width, values[i].data(), std::min(width, values[i].size()));
  }
  const Dimensions dims = dimensions();
  if (dims.size() != 1 || first_row + values.size() > dims[0]) {
    throw Error(fmt::format("HDF5: {} strings from row {} do not fit '{}'", values.size(),
                            first_row, path()));
  }
  const Dataspace file_space = select_rows(id(), dims, first_row, values.size());
  const Dataspace memory_space = Dataspace::simple({values.size()});
  check_status(
      H5Dwrite(id(), type.id(), memory_space.id(), file_space.id(), transfer, buffer.data()),
      fmt::format("write strings into '{}'", path()));
}

namespace {

std::string trimmed(const char* text, std::size_t width) {
  std::size_t length = 0;
  while (length < width && text[length] != '\0') ++length;
  return std::string(text, length);
}

}  // namespace

std::vector<std::string> Dataset::read_strings(hid_t transfer) const {
  const Handle type = file_type();
  const std::size_t width = fixed_string_length(type.id());
  const auto count = static_cast<std::size_t>(element_count());
  std::vector<char> buffer(count * width, '\0');
  check_status(H5Dread(id(), type.id(), H5S_ALL, H5S_ALL, transfer, buffer.data()),
               fmt::format("read strings of '{}'", path()));
  std::vector<std::string> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = trimmed(buffer.data() + i * width, width);
  return values;
}

void Dataset::write_string(const std::string& value, hid_t transfer) const {
  const Handle type = file_type();
  const std::size_t width = fixed_string_length(type.id());
  std::vector<char> buffer(width, '\0');
  std::memcpy(buffer.data(), value.data(), std::min(width, value.size()));
  check_status(H5Dwrite(id(), type.id(), H5S_ALL, H5S_ALL, transfer, buffer.data()),
               fmt::format("write string '{}'", path()));
}

std::string Dataset::read_string(hid_t transfer) const {
  const Handle type = file_type();
  const std::size_t width = fixed_string_length(type.id());
  std::vector<char> buffer(width, '\0');
  check_status(H5Dread(id(), type.id(), H5S_ALL, H5S_ALL, transfer, buffer.data()),
               fmt::format("read string '{}'", path()));
  return trimmed(buffer.data(), width);
}

Dataset create_string_column(const Object& location, const std::string& name, hsize_t rows,
                             std::size_t width) {
  const Handle type = fixed_string_type(width);
  const std::vector<char> empty(std::max<std::size_t>(width, 1), '\0');
  return Dataset::create(location, name, type.id(), {rows},
                         contiguous_dataset_creation(type.id(), empty.data()));
}

Dataset create_string_scalar(const Object& location, const std::string& name, std::size_t length) {
  const Handle type = fixed_string_type(length);
  return Dataset::create(location, name, type.id(), {}, contiguous_dataset_creation());
}

}  // namespace orowan::hdf5
