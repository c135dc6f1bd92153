#include "engine/checkpoint/file_seal.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>
#include <vector>

namespace orowan::engine {
namespace {

constexpr std::string_view seal_mark = "orowan-checksum:";
constexpr std::size_t seal_size = 32;  // the mark and 16 hex digits

std::string hash_text(const char* bytes, std::size_t count) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64: offset basis and prime
  for (std::size_t i = 0; i < count; ++i) {
    hash ^= static_cast<unsigned char>(bytes[i]);
    hash *= 1099511628211ull;
  }
  return fmt::format("{:016x}", hash);
}

std::vector<char> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::system_error(errno, std::generic_category(), "read '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

void seal_file(const std::string& path) {
  const std::vector<char> bytes = read_all(path);
  const std::string seal = std::string(seal_mark) + hash_text(bytes.data(), bytes.size());
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out.write(seal.data(), static_cast<std::streamsize>(seal.size()));
  out.flush();
  if (!out) throw std::system_error(errno, std::generic_category(), "seal '" + path + "'");
}

SealCheck check_seal(const std::string& path, std::string& detail) {
  const std::vector<char> bytes = read_all(path);
  if (bytes.size() < seal_size) return SealCheck::unsealed;
  const std::size_t body = bytes.size() - seal_size;
  const std::string_view seal(bytes.data() + body, seal_size);
  if (!seal.starts_with(seal_mark)) return SealCheck::unsealed;
  const std::string stored(seal.substr(seal_mark.size()));
  const std::string actual = hash_text(bytes.data(), body);
  if (stored == actual) return SealCheck::intact;
  detail = fmt::format("its bytes hash to {}, its seal says {}", actual, stored);
  return SealCheck::broken;
}

}  // namespace orowan::engine
