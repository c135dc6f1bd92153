#pragma once
// Errors of the HDF5 C API as exceptions.
//
// Every C call made through these wrappers is checked: a negative return value throws
// hdf5::Error naming what was attempted (e.g. "create dataset '/results/series/strain'") and
// the innermost message of HDF5's own error stack (e.g. "unable to open file").

#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace orowan::hdf5 {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Returns `id` if it is a valid identifier, throws Error otherwise.
hid_t check_id(hid_t id, std::string_view what);
// Throws Error if `status` is negative.
void check_status(herr_t status, std::string_view what);

// Turns off HDF5's automatic printing of its error stack to stderr for the lifetime of the
// object (our exceptions carry the message instead); restores the previous handler after.
class ErrorStackSilencer {
 public:
  ErrorStackSilencer();
  ~ErrorStackSilencer();
  ErrorStackSilencer(const ErrorStackSilencer&) = delete;
  ErrorStackSilencer& operator=(const ErrorStackSilencer&) = delete;

 private:
  H5E_auto2_t previous_function_ = nullptr;
  void* previous_data_ = nullptr;
};

}  // namespace orowan::hdf5
