#pragma once
// HDF5 datatypes: the native type of a C++ number and fixed-length strings.
//
// Strings are stored fixed-length (H5T_STR_NULLPAD, ASCII): parallel HDF5 cannot write
// variable-length data, and h5py reads them as `bytes` (`.decode()` or `.astype(str)`).

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "hdf5/handle.hpp"

namespace orowan::hdf5 {

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>)
    return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>)
    return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, std::int8_t>)
    return H5T_NATIVE_INT8;
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return H5T_NATIVE_UINT8;
  else if constexpr (std::is_same_v<T, std::int16_t>)
    return H5T_NATIVE_INT16;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return H5T_NATIVE_UINT64;
  else
    static_assert(sizeof(T) == 0, "no HDF5 native type for this C++ type");
}

// A fixed-length ASCII string type of `length` bytes (>= 1).
Handle fixed_string_type(std::size_t length);

// Size in bytes of a fixed-length string type; throws if `type` is not a fixed string.
std::size_t fixed_string_length(hid_t type);

}  // namespace orowan::hdf5
