#pragma once
// One hash of a file's bytes for every check that a file has not changed (optimize --resume's
// inputs, the benchmark's reused instance checks): 64-bit FNV-1a, cheap and stable across
// builds and machines. Not for security: it only tells an edited file from the same file.
// The same hash of a text gives stable seeds from names (the benchmark's bootstrap streams).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace wbtune::io {

// nullopt when the file cannot be read.
std::optional<std::uint64_t> fnv1a_of_file(const std::string& path);
std::uint64_t fnv1a(std::string_view bytes);

}  // namespace wbtune::io
