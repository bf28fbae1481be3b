#include "wbtune/io/file_hash.hpp"

#include <fstream>

namespace wbtune::io {

namespace {
constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;  // FNV-1a's 64-bit offset basis and prime
constexpr std::uint64_t kPrime = 0x100000001b3ULL;
}  // namespace

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = kOffsetBasis;
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * kPrime;
  return hash;
}

std::optional<std::uint64_t> fnv1a_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t hash = kOffsetBasis;
  char buffer[1 << 14];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) hash = (hash ^ static_cast<unsigned char>(buffer[i])) * kPrime;
    if (!in) break;
  }
  return hash;
}

}  // namespace wbtune::io
