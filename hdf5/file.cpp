#include "hdf5/file.hpp"

#include <fmt/format.h>

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

File File::create(const std::string& path, const PropertyList& access) {
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id());
  return File(Handle(check_id(id, fmt::format("create file '{}'", path)), H5Fclose), path);
}

File File::open(const std::string& path, Mode mode, const PropertyList& access) {
  const unsigned flags = mode == Mode::read_only ? H5F_ACC_RDONLY : H5F_ACC_RDWR;
  const hid_t id = H5Fopen(path.c_str(), flags, access.id());
  return File(Handle(check_id(id, fmt::format("open file '{}'", path)), H5Fclose), path);
}

void File::flush() const {
  check_status(H5Fflush(id(), H5F_SCOPE_GLOBAL), fmt::format("flush file '{}'", path_));
}

void File::close() {
  if (!handle_.valid()) return;
  const hid_t id = handle_.release();  // a failed close must not be retried by the destructor
  check_status(H5Fclose(id), fmt::format("close file '{}'", path_));
}

MPI_File File::mpi_file() const {
  void* handle = nullptr;
  check_status(H5Fget_vfd_handle(id(), H5P_DEFAULT, &handle),
               fmt::format("get the MPI-IO handle of '{}'", path_));
  return *static_cast<MPI_File*>(handle);
}

}  // namespace orowan::hdf5
