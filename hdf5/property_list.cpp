#include "hdf5/property_list.hpp"

#include "hdf5/error.hpp"

namespace orowan::hdf5 {

PropertyList::PropertyList(hid_t list_class)
    : handle_(check_id(H5Pcreate(list_class), "create a property list"), H5Pclose) {}

PropertyList serial_file_access(bool file_locking) {
  PropertyList list(H5P_FILE_ACCESS);
  check_status(H5Pset_fapl_sec2(list.id()), "select the sec2 driver");
  check_status(H5Pset_file_locking(list.id(), file_locking, /*ignore_when_disabled=*/true),
               "set file locking");
  return list;
}

PropertyList mpi_file_access(MPI_Comm communicator) {
  PropertyList list(H5P_FILE_ACCESS);
  check_status(H5Pset_fapl_mpio(list.id(), communicator, MPI_INFO_NULL),
               "select the MPI-IO driver");
  return list;
}

PropertyList contiguous_dataset_creation(hid_t type, const void* fill_value) {
  PropertyList list(H5P_DATASET_CREATE);
  check_status(H5Pset_layout(list.id(), H5D_CONTIGUOUS), "set a contiguous layout");
  check_status(H5Pset_alloc_time(list.id(), H5D_ALLOC_TIME_EARLY), "set early allocation");
  check_status(H5Pset_obj_track_times(list.id(), false), "turn off time tracking");
  if (fill_value != nullptr) {
    check_status(H5Pset_fill_value(list.id(), type, fill_value), "set a fill value");
    check_status(H5Pset_fill_time(list.id(), H5D_FILL_TIME_ALLOC), "set the fill time");
  } else {
    check_status(H5Pset_fill_time(list.id(), H5D_FILL_TIME_NEVER), "set the fill time");
  }
  return list;
}

PropertyList group_creation() {
  PropertyList list(H5P_GROUP_CREATE);
  check_status(H5Pset_obj_track_times(list.id(), false), "turn off time tracking");
  return list;
}

PropertyList mpi_transfer(bool collective) {
  PropertyList list(H5P_DATASET_XFER);
  check_status(
      H5Pset_dxpl_mpio(list.id(), collective ? H5FD_MPIO_COLLECTIVE : H5FD_MPIO_INDEPENDENT),
      "set the MPI-IO transfer mode");
  return list;
}

}  // namespace orowan::hdf5
