#pragma once
// 8-bit RGB images: rendered snapshot frames and their composition, written with libpng.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace wbtune::report {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major from the top row, 3 bytes per pixel

  RgbImage() = default;
  RgbImage(int width, int height, std::uint8_t fill = 255);
  std::uint8_t* at(int x, int y) { return &pixels[3 * (static_cast<std::size_t>(y) * width + x)]; }
  const std::uint8_t* at(int x, int y) const { return &pixels[3 * (static_cast<std::size_t>(y) * width + x)]; }
  // Copies `source` with its top-left corner at (x, y); parts outside are cut off.
  void paste(const RgbImage& source, int x, int y);
};

// Throws wbtune::Error naming the file when it cannot be written.
void write_png(const std::filesystem::path& file, const RgbImage& image);
// Reads any 8/16-bit PNG (grey, palette, alpha are converted to RGB); throws wbtune::Error.
RgbImage read_png(const std::filesystem::path& file);

}  // namespace wbtune::report
