#include "engine/store/storage_fault.hpp"

#include <fmt/format.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <filesystem>

namespace orowan::engine {

std::optional<std::uint64_t> free_bytes(const std::string& path) {
  std::filesystem::path place = std::filesystem::absolute(path);
  std::error_code error;
  while (!std::filesystem::exists(place, error) && place.has_parent_path() &&
         place != place.parent_path()) {
    place = place.parent_path();
  }
  struct statvfs file_system {};
  if (::statvfs(place.c_str(), &file_system) != 0) return std::nullopt;
  return static_cast<std::uint64_t>(file_system.f_bavail) * file_system.f_frsize;
}

std::string byte_text(std::uint64_t bytes) {
  const double value = static_cast<double>(bytes);
  if (value < 1e6) return fmt::format("{:.0f} kB", value / 1e3);
  if (value < 1e9) return fmt::format("{:.3g} MB", value / 1e6);
  return fmt::format("{:.3g} GB", value / 1e9);
}

StorageFault storage_fault(const std::string& what, const std::string& path,
                           std::uint64_t needed_bytes, const std::string& cause) {
  const std::optional<std::uint64_t> available = free_bytes(path);
  return StorageFault(
      fmt::format("cannot write {}: {}; it needs {}, {} free on its file system", what, cause,
                  byte_text(needed_bytes),
                  available ? byte_text(*available) + " are" : "an unknown amount is"));
}

bool is_storage_errno(int code) {
  switch (code) {
    case ENOSPC:
    case EDQUOT:
    case EROFS:
    case EIO:
    case ENOENT:
    case EACCES:
    case EPERM:
    case EFBIG:
    case ENOTDIR:
    case ESTALE:
      return true;
    default:
      return false;
  }
}

}  // namespace orowan::engine
