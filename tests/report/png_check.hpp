#pragma once
// Checks on written PNG files that do not trust the code under test: the size is read from
// the IHDR chunk bytes directly, the pixels through libpng.
#include "wbtune/report/png_image.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

namespace wbtune::report::testing {

struct PngHeader {
  bool valid = false;
  std::uint32_t width = 0, height = 0;
};

inline PngHeader read_png_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 24> bytes{};
  in.read(reinterpret_cast<char*>(bytes.data()), bytes.size());
  PngHeader header;
  const std::array<unsigned char, 8> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(signature.begin(), signature.end(), bytes.begin())) return header;
  if (std::string(bytes.begin() + 12, bytes.begin() + 16) != "IHDR") return header;
  const auto be32 = [&](int at) {
    return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) | (std::uint32_t{bytes[at + 2]} << 8) |
           std::uint32_t{bytes[at + 3]};
  };
  header.valid = true;
  header.width = be32(16);
  header.height = be32(20);
  return header;
}

// Variance of the grey level over all pixels: 0 for a blank image.
inline double grey_variance(const RgbImage& image) {
  double sum = 0.0, sum2 = 0.0;
  const double n = static_cast<double>(image.width) * image.height;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      const double g = (p[0] + p[1] + p[2]) / 3.0;
      sum += g;
      sum2 += g * g;
    }
  return sum2 / n - (sum / n) * (sum / n);
}

}  // namespace wbtune::report::testing
