#include "hdf5/dataspace.hpp"

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

Dataspace Dataspace::scalar() {
  return Dataspace(Handle(check_id(H5Screate(H5S_SCALAR), "create a scalar dataspace"), H5Sclose));
}

Dataspace Dataspace::simple(const Dimensions& dimensions) {
  const hid_t id =
      H5Screate_simple(static_cast<int>(dimensions.size()), dimensions.data(), nullptr);
  return Dataspace(Handle(check_id(id, "create a dataspace"), H5Sclose));
}

Dataspace Dataspace::adopt(hid_t id) {
  return Dataspace(Handle(check_id(id, "get a dataspace"), H5Sclose));
}

Dimensions Dataspace::dimensions() const {
  const int rank = H5Sget_simple_extent_ndims(id());
  check_status(rank, "get the rank of a dataspace");
  Dimensions dimensions(static_cast<std::size_t>(rank));
  check_status(H5Sget_simple_extent_dims(id(), dimensions.data(), nullptr),
               "get the dimensions of a dataspace");
  return dimensions;
}

hsize_t Dataspace::element_count() const {
  const hssize_t count = H5Sget_simple_extent_npoints(id());
  check_status(count < 0 ? -1 : 0, "count the elements of a dataspace");
  return static_cast<hsize_t>(count);
}

void Dataspace::select_block(const Dimensions& start, const Dimensions& count) {
  check_status(
      H5Sselect_hyperslab(id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
      "select a hyperslab");
}

}  // namespace orowan::hdf5
