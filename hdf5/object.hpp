#pragma once
// An open HDF5 object with a name space or attributes: file, group or dataset.
// Groups, existence checks and attributes live here; files and datasets in their own files.

#include <hdf5.h>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "hdf5/handle.hpp"

namespace orowan::hdf5 {

class Object {
 public:
  hid_t id() const { return handle_.id(); }
  // Full path inside the file, e.g. "/results/runs/status".
  std::string path() const;

 protected:
  Object() = default;
  explicit Object(Handle handle) : handle_(std::move(handle)) {}
  Handle handle_;
};

class Group : public Object {
 public:
  // Creates `name` (a path relative to `location`; intermediate groups are created too).
  static Group create(const Object& location, const std::string& name);
  static Group open(const Object& location, const std::string& name);

 private:
  using Object::Object;
};

// Whether `path` (relative to `location`, components separated by '/') names an object.
bool exists(const Object& location, std::string_view path);

// Scalar attributes: strings are fixed-length (see datatype.hpp). Writing replaces an existing
// attribute of the same name. In a file opened through MPI-IO these are metadata writes:
// every rank must make the same calls with the same values.
void write_attribute(const Object& object, const std::string& name, const std::string& value);
void write_attribute(const Object& object, const std::string& name, std::int64_t value);
void write_attribute(const Object& object, const std::string& name, double value);
// A 1-D int8 array attribute (e.g. CF flag_values beside an int8 column of codes).
void write_array_attribute(const Object& object, const std::string& name,
                           std::span<const std::int8_t> values);
bool has_attribute(const Object& object, const std::string& name);
std::string read_string_attribute(const Object& object, const std::string& name);
std::int64_t read_integer_attribute(const Object& object, const std::string& name);
double read_real_attribute(const Object& object, const std::string& name);

}  // namespace orowan::hdf5
