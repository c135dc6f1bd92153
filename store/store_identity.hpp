#pragma once
// Whether the file at a path is an orowan store, before anything offers store advice about it.
//
// A store is an HDF5 file (its 8-byte signature "\x89HDF\r\n\x1a\n" at offset 0, 512, 1024,
// ...) whose root carries the attribute format = "orowan-store" (store_layout.hpp). Advice such
// as "delete it and run again" is for a damaged store only: given for a YAML file or a CSV
// table it would destroy the user's data, so such a file is named "not an orowan store".

#include <string>

namespace orowan::store_layout {

enum class StoreFileKind {
  store,        // HDF5 with format = "orowan-store" at /
  missing,      // no file at the path
  not_a_store,  // not HDF5, or HDF5 without (or with another) format attribute
  unreadable,   // an HDF5 signature, but HDF5 cannot open the file (damaged or truncated)
};

struct StoreFileIdentity {
  StoreFileKind kind = StoreFileKind::missing;
  // Why it is not a store or cannot be read, e.g. "not HDF5", "no format attribute at /",
  // "HDF5 cannot open it: unable to open file"; empty for a store.
  std::string reason;
};

StoreFileIdentity identify_store_file(const std::string& path);

// Whether the file begins (or, after a user block, continues) with the HDF5 signature.
bool has_hdf5_signature(const std::string& path);

}  // namespace orowan::store_layout
