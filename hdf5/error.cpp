#include "hdf5/error.hpp"

#include <fmt/format.h>

#include <cstdlib>

namespace orowan::hdf5 {
namespace {

// What the error stack says, from the innermost entry out. HDF5's file drivers describe a
// failed system call as "... filename = 'F', ..., errno = 28, error message = 'No space left
// on device', ..." (sec2) or "name = 'F', errno = 2, error message = '...'" (open).
struct StackSummary {
  std::string innermost;       // description of the deepest entry
  std::string file;            // the file a driver entry names, if one does
  std::string system_message;  // strerror of that entry's errno
  int system_errno = 0;
};

// The text between `key` and the next quote in `description`, e.g. quoted(d, "filename = '").
std::string quoted(std::string_view description, std::string_view key) {
  const std::size_t start = description.find(key);
  if (start == std::string_view::npos) return {};
  const std::size_t first = start + key.size();
  const std::size_t end = description.find('\'', first);
  if (end == std::string_view::npos) return {};
  return std::string(description.substr(first, end - first));
}

int errno_in(std::string_view description) {
  const std::size_t start = description.find("errno = ");
  if (start == std::string_view::npos) return 0;
  return std::atoi(std::string(description.substr(start + 8, 6)).c_str());
}

StackSummary summarise_error_stack() {
  StackSummary summary;
  // H5E_WALK_UPWARD visits the most specific entry first.
  const auto visit = [](unsigned, const H5E_error2_t* error, void* data) -> herr_t {
    auto* found = static_cast<StackSummary*>(data);
    if (error->desc == nullptr || error->desc[0] == '\0') return 0;
    const std::string_view description = error->desc;
    if (found->innermost.empty()) found->innermost = description;
    if (found->system_errno == 0) {
      found->system_errno = errno_in(description);
      if (found->system_errno != 0) found->system_message = quoted(description, "message = '");
    }
    if (found->file.empty()) found->file = quoted(description, "name = '");
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, visit, &summary);
  return summary;
}

[[noreturn]] void throw_error(std::string_view what) {
  const StackSummary stack = summarise_error_stack();
  H5Eclear2(H5E_DEFAULT);
  std::string message = fmt::format("HDF5: cannot {}", what);
  if (!stack.file.empty() && what.find(stack.file) == std::string_view::npos)
    message += fmt::format(" in '{}'", stack.file);
  const std::string& cause = stack.system_message.empty() ? stack.innermost : stack.system_message;
  if (!cause.empty()) message += ": " + cause;
  throw Error(message, stack.system_errno);
}

}  // namespace

hid_t check_id(hid_t id, std::string_view what) {
  if (id < 0) throw_error(what);
  return id;
}

void check_status(herr_t status, std::string_view what) {
  if (status < 0) throw_error(what);
}

void disable_automatic_error_printing() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorStackSilencer::ErrorStackSilencer() {
  H5Eget_auto2(H5E_DEFAULT, &previous_function_, &previous_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorStackSilencer::~ErrorStackSilencer() {
  H5Eset_auto2(H5E_DEFAULT, previous_function_, previous_data_);
}

}  // namespace orowan::hdf5
