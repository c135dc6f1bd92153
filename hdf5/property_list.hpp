#pragma once
// HDF5 property lists, and the ones orowan uses.
//
// The store is written by many MPI ranks through MPI-IO: its file access list selects the
// MPI-IO driver on a communicator, every dataset is contiguous and allocated when it is created
// (so ranks later write rows independently and no metadata changes while runs are in flight),
// and object modification times are not tracked (no metadata write on a data write, and files
// written at different times hold the same bytes).

#include <hdf5.h>
#include <mpi.h>

#include <optional>

#include "hdf5/handle.hpp"

namespace orowan::hdf5 {

class PropertyList {
 public:
  // A new list of class `list_class` (H5P_FILE_ACCESS, H5P_DATASET_CREATE, ...).
  explicit PropertyList(hid_t list_class);
  hid_t id() const { return handle_.id(); }

 private:
  Handle handle_;
};

// Serial access (sec2 driver). `file_locking` false reads a file another process is writing
// (HDF5_USE_FILE_LOCKING=FALSE semantics); the latest file format bounds are never requested,
// so HDF5 1.10 and h5py read everything.
PropertyList serial_file_access(bool file_locking = true);

// Parallel access through MPI-IO on `communicator` (all its ranks open the file together).
PropertyList mpi_file_access(MPI_Comm communicator);

// Contiguous layout, storage allocated at creation, not tracking times; `fill_value` (of the
// dataset's native type `type`) is written into the whole allocation when given.
PropertyList contiguous_dataset_creation(hid_t type = H5T_NATIVE_DOUBLE,
                                         const void* fill_value = nullptr);

// Group creation without time tracking.
PropertyList group_creation();

// Data transfer: independent (each rank on its own) or collective MPI-IO.
PropertyList mpi_transfer(bool collective);

}  // namespace orowan::hdf5
