#pragma once
// HDF5 dataspaces: the shape of a dataset or of a memory buffer, and hyperslab selections.

#include <hdf5.h>

#include <vector>

#include "hdf5/handle.hpp"

namespace orowan::hdf5 {

using Dimensions = std::vector<hsize_t>;

class Dataspace {
 public:
  static Dataspace scalar();
  static Dataspace simple(const Dimensions& dimensions);
  // Takes ownership of a dataspace id (e.g. from H5Dget_space).
  static Dataspace adopt(hid_t id);

  hid_t id() const { return handle_.id(); }
  Dimensions dimensions() const;
  hsize_t element_count() const;
  // Selects the block [start, start + count) (one entry per dimension).
  void select_block(const Dimensions& start, const Dimensions& count);

 private:
  explicit Dataspace(Handle handle) : handle_(std::move(handle)) {}
  Handle handle_;
};

}  // namespace orowan::hdf5
