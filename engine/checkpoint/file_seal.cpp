#include "engine/checkpoint/file_seal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>
#include <vector>

namespace orowan::engine {
namespace {

constexpr std::string_view seal_mark = "orowan-checksum:";
constexpr std::size_t seal_size = 32;  // the mark and 16 hex digits

// FNV-1a 64 of the first `count` bytes of `in`, read in pieces: a checkpoint of a large run is
// tens of MB, which must not be held a second time (the worker's memory, memory_estimate.hpp).
std::string hash_text(std::ifstream& in, std::uintmax_t count, const std::string& path) {
  std::uint64_t hash = 14695981039346656037ull;  // offset basis
  std::vector<char> piece(1 << 20);
  while (count > 0) {
    const auto length = static_cast<std::streamsize>(std::min<std::uintmax_t>(count, piece.size()));
    if (!in.read(piece.data(), length))
      throw std::system_error(errno ? errno : EIO, std::generic_category(), "read '" + path + "'");
    for (std::streamsize i = 0; i < length; ++i) {
      hash ^= static_cast<unsigned char>(piece[static_cast<std::size_t>(i)]);
      hash *= 1099511628211ull;  // prime
    }
    count -= static_cast<std::uintmax_t>(length);
  }
  return fmt::format("{:016x}", hash);
}

std::ifstream open_for_reading(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::system_error(errno ? errno : EIO, std::generic_category(), "open '" + path + "'");
  return in;
}

}  // namespace

void seal_file(const std::string& path) {
  std::string seal;
  {
    std::ifstream in = open_for_reading(path);
    seal = std::string(seal_mark) + hash_text(in, std::filesystem::file_size(path), path);
  }
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out.write(seal.data(), static_cast<std::streamsize>(seal.size()));
  out.flush();
  if (!out)
    throw std::system_error(errno ? errno : EIO, std::generic_category(), "seal '" + path + "'");
}

SealCheck check_seal(const std::string& path, std::string& detail) {
  const std::uintmax_t size = std::filesystem::file_size(path);
  if (size < seal_size) return SealCheck::unsealed;
  std::ifstream in = open_for_reading(path);
  std::string seal(seal_size, '\0');
  in.seekg(static_cast<std::streamoff>(size - seal_size));
  if (!in.read(seal.data(), static_cast<std::streamsize>(seal_size)))
    throw std::system_error(errno ? errno : EIO, std::generic_category(), "read '" + path + "'");
  if (!std::string_view(seal).starts_with(seal_mark)) return SealCheck::unsealed;
  const std::string stored = seal.substr(seal_mark.size());
  in.seekg(0);
  const std::string actual = hash_text(in, size - seal_size, path);
  if (stored == actual) return SealCheck::intact;
  detail = fmt::format("its bytes hash to {}, its seal says {}", actual, stored);
  return SealCheck::broken;
}

}  // namespace orowan::engine
