#include "app/output_location.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

#include "engine/checkpoint/checkpoint_file.hpp"

namespace orowan::app {
namespace fs = std::filesystem;

std::optional<std::string> unwritable_file_reason(const std::string& path) {
  if (path.empty()) return "no file name";
  std::error_code error;
  const fs::path file(path);
  const fs::path directory = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const fs::file_status directory_status = fs::status(directory, error);
  if (!fs::exists(directory_status))
    return fmt::format("the directory '{}' does not exist", directory.string());
  if (!fs::is_directory(directory_status))
    return fmt::format("'{}' is not a directory", directory.string());
  // Creating a file (or the temporary `<store>.new` that replaces one) needs write and search
  // permission on the directory.
  if (access(directory.c_str(), W_OK | X_OK) != 0)
    return fmt::format("the directory '{}' is not writable", directory.string());
  const fs::file_status file_status = fs::status(file, error);
  if (fs::is_directory(file_status)) return fmt::format("'{}' is a directory", path);
  if (fs::exists(file_status) && access(file.c_str(), R_OK | W_OK) != 0)
    return fmt::format("'{}' exists and is not writable", path);
  return std::nullopt;
}

std::optional<std::string> unwritable_store_reason(const std::string& store_path) {
  if (auto reason = unwritable_file_reason(store_path)) return reason;
  const std::string checkpoints = engine::checkpoint_directory(store_path);
  std::error_code error;
  const fs::file_status status = fs::status(checkpoints, error);
  if (fs::exists(status) && !fs::is_directory(status))
    return fmt::format("'{}', the place of its checkpoints, is not a directory", checkpoints);
  if (fs::is_directory(status) && access(checkpoints.c_str(), W_OK | X_OK) != 0)
    return fmt::format("its checkpoint directory '{}' is not writable", checkpoints);
  return std::nullopt;
}

std::optional<std::string> read_only_store_reason(const std::string& store_path) {
  const fs::path store(store_path);
  const fs::path directory = store.has_parent_path() ? store.parent_path() : fs::path(".");
  for (const fs::path& place :
       {directory, store, fs::path(engine::checkpoint_directory(store_path))}) {
    std::error_code error;
    if (!fs::exists(place, error)) continue;
    if (access(place.c_str(), W_OK) != 0 && errno == EROFS)
      return fmt::format("'{}' is on a read-only file system", place.string());
  }
  return std::nullopt;
}

}  // namespace orowan::app
