#pragma once
// A seal at the end of a checkpoint file: 32 bytes, "orowan-checksum:" and 16 hex digits of
// the 64-bit FNV-1a hash of every byte before it, appended once HDF5 has closed the file. A file
// whose bytes changed after it was written (lost blocks, a copy cut short, a flipped bit, in the
// numbers or in HDF5's metadata) is told by its seal before HDF5 parses it: HDF5 1.10 checksums
// only part of its metadata, and a damaged link heap can crash it.
//
// HDF5 ignores bytes beyond the end of the data it wrote (its superblock records that end), so
// a sealed file is an ordinary HDF5 file to every reader (h5py, h5dump).

#include <string>

namespace orowan::engine {

void seal_file(const std::string& path);

enum class SealCheck {
  intact,    // the seal matches the bytes before it
  broken,    // a seal whose hash differs from the bytes before it
  unsealed,  // no seal: a file written before seals existed, or one cut short
};
// `detail` says what was found for a broken seal.
SealCheck check_seal(const std::string& path, std::string& detail);

}  // namespace orowan::engine
