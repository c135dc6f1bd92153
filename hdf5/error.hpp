#pragma once
// Errors of the HDF5 C API as exceptions.
//
// Every C call made through these wrappers is checked: a negative return value throws
// hdf5::Error, one line naming what was attempted, the file and the innermost cause on HDF5's
// error stack, e.g. "HDF5: cannot close file 'x.h5.tmp': No space left on device". The cause
// is the operating system's message when the stack holds one (HDF5's file drivers record
// errno), else the deepest description HDF5 gave.
//
// HDF5 also prints its whole error stack to stderr by default, dozens of lines per failure
// and per rank; orowan turns that off in every process (disable_automatic_error_printing) and
// reports the exception's line instead.

#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace orowan::hdf5 {

struct Error : std::runtime_error {
  explicit Error(const std::string& message, int system_errno = 0)
      : std::runtime_error(message), system_errno(system_errno) {}
  // errno of the failed system call under the error (ENOSPC, EROFS, ...), 0 if there was none.
  int system_errno = 0;
};

// Returns `id` if it is a valid identifier, throws Error otherwise.
hid_t check_id(hid_t id, std::string_view what);
// Throws Error if `status` is negative.
void check_status(herr_t status, std::string_view what);

// Turns off HDF5's automatic printing of its error stack for the whole process (every thread
// that uses the default stack). Called once at start-up, by every rank.
void disable_automatic_error_printing();

// Turns off HDF5's automatic printing of its error stack to stderr for the lifetime of the
// object (our exceptions carry the message instead); restores the previous handler after.
// For callers that may run before disable_automatic_error_printing (tests, libraries).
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
