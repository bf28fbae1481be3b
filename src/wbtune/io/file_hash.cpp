#include "wbtune/io/file_hash.hpp"

#include <fstream>

namespace wbtune::io {

std::optional<std::uint64_t> fnv1a_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a's 64-bit offset basis and prime
  char buffer[1 << 14];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) hash = (hash ^ static_cast<unsigned char>(buffer[i])) * 0x100000001b3ULL;
    if (!in) break;
  }
  return hash;
}

}  // namespace wbtune::io
