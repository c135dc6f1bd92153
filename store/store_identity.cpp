#include "store/store_identity.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>

#include "hdf5/error.hpp"
#include "hdf5/file.hpp"
#include "hdf5/object.hpp"
#include "store/store_layout.hpp"

namespace orowan::store_layout {
namespace {

constexpr std::array<char, 8> hdf5_signature = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};

}  // namespace

bool has_hdf5_signature(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  // HDF5 looks for its superblock at 0 and then at every power of two from 512 (a user block
  // may precede it), as H5Fis_hdf5 does.
  for (std::uint64_t offset = 0; file; offset = offset == 0 ? 512 : offset * 2) {
    std::array<char, 8> bytes{};
    file.seekg(static_cast<std::streamoff>(offset));
    if (!file.read(bytes.data(), bytes.size())) return false;
    if (bytes == hdf5_signature) return true;
  }
  return false;
}

StoreFileIdentity identify_store_file(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return {StoreFileKind::missing, "no such file"};
  if (std::filesystem::is_directory(path, error))
    return {StoreFileKind::not_a_store, "a directory"};
  if (!has_hdf5_signature(path)) return {StoreFileKind::not_a_store, "not HDF5"};
  const hdf5::ErrorStackSilencer quiet;
  try {
    const hdf5::File file = hdf5::File::open(path, hdf5::File::Mode::read_only,
                                             hdf5::serial_file_access(/*file_locking=*/false));
    if (!hdf5::has_attribute(file, "format"))
      return {StoreFileKind::not_a_store, "HDF5, but no format attribute at /"};
    const std::string format = hdf5::read_string_attribute(file, "format");
    if (format != format_name) {
      return {StoreFileKind::not_a_store,
              fmt::format("HDF5 with format = \"{}\" at /, not \"{}\"", format, format_name)};
    }
  } catch (const std::exception& failure) {
    return {StoreFileKind::unreadable, fmt::format("HDF5 cannot open it: {}", failure.what())};
  }
  return {StoreFileKind::store, ""};
}

}  // namespace orowan::store_layout
