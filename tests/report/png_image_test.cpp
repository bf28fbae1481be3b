#include "png_check.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/report/png_image.hpp"
#include "wbtune/report/text_file.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>

namespace wbtune::report {
namespace {
namespace fs = std::filesystem;

TEST(PngImage, RoundTripKeepsEveryPixelAndTheHeaderSize) {
  RgbImage image(37, 23);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = static_cast<std::uint8_t>(7 * x);
      p[1] = static_cast<std::uint8_t>(11 * y);
      p[2] = static_cast<std::uint8_t>(x * y);
    }
  const fs::path file = fs::temp_directory_path() / "wbtune_report_png_roundtrip.png";
  write_png(file, image);
  const testing::PngHeader header = testing::read_png_header(file);
  ASSERT_TRUE(header.valid);
  EXPECT_EQ(header.width, 37u);
  EXPECT_EQ(header.height, 23u);
  const RgbImage back = read_png(file);
  ASSERT_EQ(back.width, image.width);
  ASSERT_EQ(back.height, image.height);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(PngImage, PasteCopiesIntoPlaceAndClipsAtTheBorder) {
  RgbImage canvas(10, 6, 0);
  RgbImage patch(4, 4, 200);
  canvas.paste(patch, 8, 4);  // only a 2 x 2 corner fits
  int painted = 0;
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x) painted += canvas.at(x, y)[0] == 200;
  EXPECT_EQ(painted, 4);
  EXPECT_EQ(canvas.at(9, 5)[1], 200);
  EXPECT_EQ(canvas.at(7, 5)[1], 0);
}

TEST(PngImage, ReadingANonPngFileNamesIt) {
  const fs::path file = fs::temp_directory_path() / "wbtune_report_not_a.png";
  std::ofstream(file) << "GIF89a not a png";
  try {
    read_png(file);
    FAIL() << "expected wbtune::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(PngImage, WritingIntoAMissingFolderThrowsNamingTheFile) {
  const fs::path file = fs::temp_directory_path() / "wbtune_no_such_folder" / "x.png";
  try {
    write_png(file, RgbImage(4, 4));
    FAIL() << "expected wbtune::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.png"), std::string::npos) << e.what();
  }
}

// Issue 18 item 8 for the report's own files: a link planted where report.html or a figure
// goes is refused, its target left as it was; an ordinary file there is replaced.
TEST(ResultFiles, AreNeverWrittenThroughASymbolicLink) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune_result_files_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "victim") << "keep me\n";
  fs::create_symlink(dir / "victim", dir / "report.html");
  fs::create_symlink(dir / "victim", dir / "cost.png");
  const auto message_of = [](const auto& write) -> std::string {
    try {
      write();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message_of([&] { write_text_file(dir / "report.html", "<html></html>"); }).find("symbolic link"), std::string::npos);
  EXPECT_NE(message_of([&] { write_png(dir / "cost.png", RgbImage(4, 4)); }).find("symbolic link"), std::string::npos);
  std::ifstream victim(dir / "victim");
  std::string text;
  std::getline(victim, text);
  EXPECT_EQ(text, "keep me");
  std::ofstream(dir / "plain.html") << "old, longer text\n";
  write_text_file(dir / "plain.html", "new");
  std::ifstream plain(dir / "plain.html");
  std::getline(plain, text);
  EXPECT_EQ(text, "new");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wbtune::report
