#pragma once
// An HDF5 file, serial (sec2) or parallel (MPI-IO) depending on its access property list.

#include <hdf5.h>
#include <mpi.h>

#include <string>

#include "hdf5/object.hpp"
#include "hdf5/property_list.hpp"

namespace orowan::hdf5 {

class File : public Object {
 public:
  enum class Mode { read_only, read_write };

  // Creates `path`, replacing any file there. Through MPI-IO this is collective.
  static File create(const std::string& path, const PropertyList& access);
  static File open(const std::string& path, Mode mode, const PropertyList& access);

  File() = default;
  const std::string& file_path() const { return path_; }
  bool is_open() const { return handle_.valid(); }
  // Writes all cached metadata and data to the file. Collective through MPI-IO.
  void flush() const;
  // Closes now and reports failure (the destructor closes silently). Collective through MPI-IO.
  void close();
  // The MPI file handle under a file opened through MPI-IO.
  MPI_File mpi_file() const;

 private:
  File(Handle handle, std::string path) : Object(std::move(handle)), path_(std::move(path)) {}
  std::string path_;
};

}  // namespace orowan::hdf5
