#include "wbtune/report/png_image.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/report/text_file.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace wbtune::report {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through a callback; throwing from it unwinds through C frames, so
// libpng's own setjmp/longjmp mechanism is used and the message kept here.
struct PngErrorState {
  char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

}  // namespace

RgbImage::RgbImage(int w, int h, std::uint8_t fill)
    : width(w), height(h), pixels(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {
  if (w <= 0 || h <= 0) throw Error("image size must be positive, got " + std::to_string(w) + " x " + std::to_string(h));
}

void RgbImage::paste(const RgbImage& source, int x0, int y0) {
  for (int y = 0; y < source.height; ++y) {
    const int ty = y0 + y;
    if (ty < 0 || ty >= height) continue;
    for (int x = 0; x < source.width; ++x) {
      const int tx = x0 + x;
      if (tx < 0 || tx >= width) continue;
      std::memcpy(at(tx, ty), source.at(x, y), 3);
    }
  }
}

void write_png(const std::filesystem::path& file, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw Error("cannot write " + file.string() + ": image buffer does not match its size");
  ResultFile out = open_result_file(file);
  PngErrorState state;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw Error("cannot write " + file.string() + ": libpng out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("cannot write " + file.string() + ": libpng: " + state.message);
  }
  png_init_io(png, out.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.at(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  close_result_file(std::move(out), file);
}

RgbImage read_png(const std::filesystem::path& file) {
  FilePtr in(std::fopen(file.c_str(), "rb"));
  if (!in) throw Error("cannot open " + file.string() + ": " + std::strerror(errno));
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, in.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw Error(file.string() + " is not a PNG file");
  PngErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error("cannot read " + file.string() + ": libpng out of memory");
  }
  // Declared before setjmp so the longjmp target never skips its construction.
  RgbImage image;
  std::vector<png_bytep> row_pointers;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error("cannot read " + file.string() + ": libpng: " + state.message);
  }
  png_init_io(png, in.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  const int width = static_cast<int>(png_get_image_width(png, info));
  const int height = static_cast<int>(png_get_image_height(png, info));
  image.width = width;
  image.height = height;
  image.pixels.assign(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  row_pointers.resize(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) row_pointers[static_cast<std::size_t>(y)] = image.at(0, y);
  png_read_image(png, row_pointers.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace wbtune::report
