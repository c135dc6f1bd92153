#include "hdf5/dimension_scale.hpp"

#include <fmt/format.h>
#include <hdf5_hl.h>

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

void make_dimension_scale(const Dataset& scale, const std::string& name) {
  check_status(H5DSset_scale(scale.id(), name.c_str()),
               fmt::format("make '{}' the dimension scale '{}'", scale.path(), name));
}

void attach_dimension_scale(const Dataset& data, const Dataset& scale, unsigned dimension) {
  check_status(H5DSattach_scale(data.id(), scale.id(), dimension),
               fmt::format("attach the scale '{}' to dimension {} of '{}'", scale.path(), dimension,
                           data.path()));
}

bool has_dimension_scale(const Dataset& data, unsigned dimension) {
  const int count = H5DSget_num_scales(data.id(), dimension);
  return count > 0;
}

}  // namespace orowan::hdf5
