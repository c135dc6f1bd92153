#include "hdf5/error.hpp"

#include <fmt/format.h>

namespace orowan::hdf5 {
namespace {

// The deepest (most specific) description on the current thread's HDF5 error stack.
std::string innermost_error_message() {
  std::string message;
  const auto visit = [](unsigned, const H5E_error2_t* error, void* data) -> herr_t {
    auto* text = static_cast<std::string*>(data);
    if (error->desc != nullptr && error->desc[0] != '\0') *text = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, visit, &message);
  return message;
}

[[noreturn]] void throw_error(std::string_view what) {
  const std::string detail = innermost_error_message();
  H5Eclear2(H5E_DEFAULT);
  if (detail.empty()) throw Error(fmt::format("HDF5: cannot {}", what));
  throw Error(fmt::format("HDF5: cannot {}: {}", what, detail));
}

}  // namespace

hid_t check_id(hid_t id, std::string_view what) {
  if (id < 0) throw_error(what);
  return id;
}

void check_status(herr_t status, std::string_view what) {
  if (status < 0) throw_error(what);
}

ErrorStackSilencer::ErrorStackSilencer() {
  H5Eget_auto2(H5E_DEFAULT, &previous_function_, &previous_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorStackSilencer::~ErrorStackSilencer() {
  H5Eset_auto2(H5E_DEFAULT, previous_function_, previous_data_);
}

}  // namespace orowan::hdf5
