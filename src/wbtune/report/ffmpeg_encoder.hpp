#pragma once
// An H.264 MP4 file written by ffmpeg run as a subprocess: raw RGB frames (RgbImage, all of
// one size) go down a pipe to its stdin. ffmpeg's own messages are kept in a temporary file
// and quoted in the Error when it fails. The file appears under its name only when ffmpeg
// finished successfully (it writes FILE.partial.mp4 first).
#include "wbtune/report/png_image.hpp"

#include <filesystem>
#include <string>

namespace wbtune::report {

struct EncoderSettings {
  std::string ffmpeg = "ffmpeg";  // executable; looked up in PATH unless it contains a '/'
  double fps = 30.0;
  int crf = 23;                     // x264 quality (lower = better, larger)
  std::string preset = "veryfast";  // x264 speed preset
};

// The absolute path of `program` (looked up in PATH unless it contains '/'), or "" if there
// is no executable file of that name.
std::string find_executable(const std::string& program);

class FfmpegEncoder {
 public:
  // Starts ffmpeg for frames of width x height (both even: H.264 with 4:2:0 chroma needs it).
  // Throws wbtune::Error when ffmpeg is not found or cannot be started.
  FfmpegEncoder(const std::filesystem::path& file, int width, int height, const EncoderSettings& settings = {});
  ~FfmpegEncoder();  // an unfinished encoder kills ffmpeg and removes the partial file
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  // Throws wbtune::Error for a frame of another size or when ffmpeg stopped reading.
  void write(const RgbImage& frame);
  // Closes the pipe, waits for ffmpeg and renames the file into place; throws wbtune::Error
  // with ffmpeg's messages when it failed.
  void finish();
  int frames() const { return frames_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  void stop_child();

  std::filesystem::path file_, partial_, log_;
  int width_, height_;
  std::string ffmpeg_;
  int pipe_ = -1;
  int pid_ = -1;
  int frames_ = 0;
};

}  // namespace wbtune::report
