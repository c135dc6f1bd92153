#include "hdf5/datatype.hpp"

#include <algorithm>

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

Handle fixed_string_type(std::size_t length) {
  Handle type(check_id(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  check_status(H5Tset_size(type.id(), std::max<std::size_t>(length, 1)), "size a string type");
  check_status(H5Tset_strpad(type.id(), H5T_STR_NULLPAD), "pad a string type");
  check_status(H5Tset_cset(type.id(), H5T_CSET_ASCII), "set a string character set");
  return type;
}

std::size_t fixed_string_length(hid_t type) {
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0) {
    throw Error("HDF5: expected a fixed-length string");
  }
  return H5Tget_size(type);
}

}  // namespace orowan::hdf5
