#include "hdf5/link.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

void remove_if_exists(const hdf5::Object& location, const std::string& path) {
  if (!hdf5::exists(location, path)) return;
  hdf5::check_status(H5Ldelete(location.id(), path.c_str(), H5P_DEFAULT),
                     fmt::format("remove '{}'", path));
}

}  // namespace orowan::hdf5
