#include "hdf5/object.hpp"

#include <fmt/format.h>

#include <vector>

#include "hdf5/dataspace.hpp"
#include "hdf5/datatype.hpp"
#include "hdf5/error.hpp"
#include "hdf5/property_list.hpp"

namespace orowan::hdf5 {

std::string Object::path() const {
  const ssize_t length = H5Iget_name(id(), nullptr, 0);
  check_status(length < 0 ? -1 : 0, "get an object's name");
  std::string name(static_cast<std::size_t>(length) + 1, '\0');
  H5Iget_name(id(), name.data(), name.size());
  name.resize(static_cast<std::size_t>(length));
  return name;
}

Group Group::create(const Object& location, const std::string& name) {
  PropertyList link_creation(H5P_LINK_CREATE);
  check_status(H5Pset_create_intermediate_group(link_creation.id(), 1),
               "allow intermediate groups");
  const PropertyList creation = group_creation();
  const hid_t id =
      H5Gcreate2(location.id(), name.c_str(), link_creation.id(), creation.id(), H5P_DEFAULT);
  return Group(Handle(check_id(id, fmt::format("create group '{}'", name)), H5Gclose));
}

Group Group::open(const Object& location, const std::string& name) {
  const hid_t id = H5Gopen2(location.id(), name.c_str(), H5P_DEFAULT);
  return Group(Handle(check_id(id, fmt::format("open group '{}'", name)), H5Gclose));
}

bool exists(const Object& location, std::string_view path) {
  // H5Lexists fails (rather than saying no) when an intermediate component is missing, so the
  // path is checked one component at a time.
  std::string prefix = path.starts_with('/') ? "/" : "";
  std::size_t begin = prefix.size();
  while (begin < path.size()) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    if (end > begin) {
      if (!prefix.empty() && prefix.back() != '/') prefix += '/';
      prefix += path.substr(begin, end - begin);
      const htri_t found = H5Lexists(location.id(), prefix.c_str(), H5P_DEFAULT);
      check_status(found < 0 ? -1 : 0, fmt::format("look up '{}'", prefix));
      if (found == 0) return false;
      if (H5Oexists_by_name(location.id(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    begin = end + 1;
  }
  return true;
}

namespace {

void write_attribute_bytes(const Object& object, const std::string& name, hid_t type,
                           const void* value, const Dataspace& space = Dataspace::scalar()) {
  if (has_attribute(object, name)) {
    check_status(H5Adelete(object.id(), name.c_str()), fmt::format("replace attribute '{}'", name));
  }
  Handle attribute(
      check_id(H5Acreate2(object.id(), name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
               fmt::format("create attribute '{}'", name)),
      H5Aclose);
  check_status(H5Awrite(attribute.id(), type, value), fmt::format("write attribute '{}'", name));
}

Handle open_attribute(const Object& object, const std::string& name) {
  return Handle(check_id(H5Aopen(object.id(), name.c_str(), H5P_DEFAULT),
                         fmt::format("open attribute '{}' of '{}'", name, object.path())),
                H5Aclose);
}

template <class T>
T read_number_attribute(const Object& object, const std::string& name) {
  const Handle attribute = open_attribute(object, name);
  T value{};
  check_status(H5Aread(attribute.id(), native_type<T>(), &value),
               fmt::format("read attribute '{}'", name));
  return value;
}

}  // namespace

void write_attribute(const Object& object, const std::string& name, const std::string& value) {
  const Handle type = fixed_string_type(value.size());
  // A buffer of at least one byte: an empty string is stored as one NUL (read back as "").
  std::string buffer = value;
  buffer.resize(std::max<std::size_t>(value.size(), 1), '\0');
  write_attribute_bytes(object, name, type.id(), buffer.data());
}

void write_attribute(const Object& object, const std::string& name, std::int64_t value) {
  write_attribute_bytes(object, name, H5T_NATIVE_INT64, &value);
}

void write_attribute(const Object& object, const std::string& name, double value) {
  write_attribute_bytes(object, name, H5T_NATIVE_DOUBLE, &value);
}

void write_array_attribute(const Object& object, const std::string& name,
                           std::span<const std::int8_t> values) {
  write_attribute_bytes(object, name, H5T_NATIVE_INT8, values.data(),
                        Dataspace::simple({static_cast<hsize_t>(values.size())}));
}

bool has_attribute(const Object& object, const std::string& name) {
  const htri_t found = H5Aexists(object.id(), name.c_str());
  check_status(found < 0 ? -1 : 0, fmt::format("look up attribute '{}'", name));
  return found > 0;
}

std::string read_string_attribute(const Object& object, const std::string& name) {
  const Handle attribute = open_attribute(object, name);
  const Handle file_type(check_id(H5Aget_type(attribute.id()), "get an attribute's type"),
                         H5Tclose);
  if (H5Tis_variable_str(file_type.id()) > 0) {
    // Written by another tool (e.g. h5py's default str): read as a variable-length string.
    Handle memory_type(check_id(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
    check_status(H5Tset_size(memory_type.id(), H5T_VARIABLE), "size a string type");
    char* text = nullptr;
    check_status(H5Aread(attribute.id(), memory_type.id(), &text),
                 fmt::format("read attribute '{}'", name));
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t length = fixed_string_length(file_type.id());
  std::string value(length, '\0');
  const Handle memory_type = fixed_string_type(length);
  check_status(H5Aread(attribute.id(), memory_type.id(), value.data()),
               fmt::format("read attribute '{}'", name));
  value.resize(value.find('\0') == std::string::npos ? length : value.find('\0'));
  return value;
}

std::int64_t read_integer_attribute(const Object& object, const std::string& name) {
  return read_number_attribute<std::int64_t>(object, name);
}

double read_real_attribute(const Object& object, const std::string& name) {
  return read_number_attribute<double>(object, name);
}

}  // namespace orowan::hdf5
