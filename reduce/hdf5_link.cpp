#include "hdf5_link.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "engine/hdf5/error.hpp"

namespace orowan::reduce {

void remove_if_exists(const hdf5::Object& location, const std::string& path) {
  if (!hdf5::exists(location, path)) return;
  hdf5::check_status(H5Ldelete(location.id(), path.c_str(), H5P_DEFAULT),
                     fmt::format("remove '{}'", path));
}

}  // namespace orowan::reduce
