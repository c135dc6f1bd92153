#include "hdf5/library_exit.hpp"

#include <hdf5.h>

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

void skip_library_cleanup_at_exit() {
  check_status(H5dont_atexit(), "turn off HDF5's exit cleanup");
}

}  // namespace orowan::hdf5
