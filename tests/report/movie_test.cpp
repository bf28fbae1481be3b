// Movies of a results directory: decoded back with ffmpeg (not with the code under test), the
// first frame is the snapshot at t = 0 within the codec's loss, the frame count follows the
// trial duration and speed, and bad input (no pose logs, an unknown trial, no ffmpeg, a failing
// ffmpeg) is a clear error that leaves no file behind.
#include "png_check.hpp"
#include "results_fixture.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/movie.hpp"
#include "wbtune/report/offscreen_renderer.hpp"
#include "wbtune/report/results_reader.hpp"
#include "wbtune/report/snapshot_strip.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace wbtune::report {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string run_capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[4096];
  std::size_t n;
  while (pipe && (n = fread(buffer, 1, sizeof buffer, pipe.get())) > 0) out.append(buffer, n);
  return out;
}

// Frame `index` of the movie as RGB, decoded by ffmpeg.
RgbImage decode_frame(const fs::path& movie, int width, int height, int index = 0) {
  const std::string bytes = run_capture("ffmpeg -v error -i '" + movie.string() + "' -vf 'select=eq(n\\," +
                                        std::to_string(index) + ")' -frames:v 1 -f rawvideo -pix_fmt rgb24 -");
  RgbImage image(width, height);
  EXPECT_EQ(bytes.size(), image.pixels.size());
  if (bytes.size() == image.pixels.size()) std::copy(bytes.begin(), bytes.end(), image.pixels.begin());
  return image;
}

// "frames,width,height" of the video stream, as ffprobe counts them.
std::string probe(const fs::path& movie) {
  std::string out = run_capture("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                                "stream=nb_read_frames,width,height -of csv=p=0 '" + movie.string() + "'");
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// Mean absolute difference per channel of the left `width` columns of `a` and all of `b`.
double mean_difference(const RgbImage& a, const RgbImage& b) {
  double sum = 0.0;
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(int{a.at(x, y)[c]} - int{b.at(x, y)[c]});
  return sum / (3.0 * b.width * b.height);
}

struct SceneAndSnapshot {
  RgbImage at_start, later;
};

// The nominal trial's snapshots at t = 0 and t = 2.5 s, rendered as report.html's strips are
// (with the movie's quality settings: no anti-aliasing, no shadows).
SceneAndSnapshot snapshots(const fs::path& dir, int width, int height) {
  const Summary summary = read_summary(dir);
  char error[1000] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> model(mj_loadXML(summary.scene_model.c_str(), nullptr, error, sizeof error),
                                                     mj_deleteModel);
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(model.get()), mj_deleteData);
  use_movie_quality(*model);
  OffscreenRenderer renderer(*model, width, height);
  const CsvTable table = read_csv(trial_qpos_csv_path(dir, summary.nominal.trial));
  const std::string title = "nominal (trial " + std::to_string(summary.nominal.trial) + ")";
  const CameraView camera = run_camera(summary.camera, *model, *data, map_qpos_columns(*model, table), table.rows.front());
  return {render_snapshot_strip(renderer, *model, *data, table, {0.0}, camera, title),
          render_snapshot_strip(renderer, *model, *data, table, {2.5}, camera, title)};
}

TEST(Movie, TheFirstFrameIsTheSnapshotAtTimeZeroWithinTheCodecLoss) {
  const fs::path dir = testing::make_results_dir("movie_first_frame");
  MovieOptions options;
  options.panel_width = 240;
  options.panel_height = 320;
  const MovieResult movie = write_movie(dir, dir / "m.mp4", options);
  ASSERT_EQ(movie.trials, (std::vector<int>{0, 7}));
  ASSERT_EQ(movie.width, 2 * 240 + 4);
  const RgbImage first = decode_frame(dir / "m.mp4", movie.width, movie.height);
  const SceneAndSnapshot expected = snapshots(dir, 240, 320);
  const double to_start = mean_difference(first, expected.at_start);
  const double to_later = mean_difference(first, expected.later);
  std::printf("first frame vs snapshot at t = 0: mean |difference| %.2f of 255 per channel; vs t = 2.5 s: %.2f\n", to_start,
              to_later);
  EXPECT_GT(testing::grey_variance(first), 1.0);
  EXPECT_LT(to_start, 3.0);
  EXPECT_GT(to_later, 2.0 * to_start);  // the comparison sees the robot move
}

TEST(Movie, FramesFollowTheLongestTrialAtTheChosenSpeedAndRate) {
  const fs::path dir = testing::make_results_dir("movie_frames");
  MovieOptions options;
  options.panel_width = 160;
  options.panel_height = 200;
  options.trials = {7};
  options.speed = 2.0;
  const MovieResult fast = write_movie(dir, dir / "fast.mp4", options);
  // Trial 7 of the fixture lasts 2.2 s: at twice real time and 30 fps, floor(2.2 / 2 * 30) + 1 frames.
  EXPECT_EQ(fast.frames, 34);
  EXPECT_EQ(probe(dir / "fast.mp4"), "160,200,34");
  options.trials = {0, 7};
  options.speed = 1.0;
  options.encoder.fps = 10.0;
  const MovieResult both = write_movie(dir, dir / "both.mp4", options);
  EXPECT_EQ(both.frames, 31);  // the nominal trial lasts 3.0 s
  EXPECT_EQ(probe(dir / "both.mp4"), "324,200,31");
  EXPECT_NEAR(both.duration_s, 3.1, 1e-9);
}

TEST(Movie, AFolderWithoutPoseLogsIsAnErrorNamingIt) {
  testing::FixtureOptions fixture;
  fixture.qpos = false;
  const fs::path dir = testing::make_results_dir("movie_no_qpos", fixture);
  try {
    write_movie(dir, dir / "m.mp4");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(dir.string()), HasSubstr("no trial_NNNN_qpos.csv")));
  }
  EXPECT_FALSE(fs::exists(dir / "m.mp4"));
}

TEST(Movie, ATrialWithoutALogIsAnErrorListingTheTrialsThatHaveOne) {
  const fs::path dir = testing::make_results_dir("movie_bad_trial");
  MovieOptions options;
  options.trials = {0, 42};
  try {
    write_movie(dir, dir / "m.mp4", options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("trial 42"), HasSubstr("trial_0042_qpos.csv"), HasSubstr("trials with qpos logs: 0,")));
  }
  EXPECT_FALSE(fs::exists(dir / "m.mp4"));
}

TEST(Movie, FfmpegMissingFromPathIsAnErrorSayingWhatToInstall) {
  const fs::path dir = testing::make_results_dir("movie_no_ffmpeg");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (dir / "empty-bin").c_str(), 1);
  std::string message;
  try {
    write_movie(dir, dir / "m.mp4");
  } catch (const Error& e) {
    message = e.what();
  }
  setenv("PATH", path.c_str(), 1);
  EXPECT_THAT(message, AllOf(HasSubstr("'ffmpeg' not found on PATH"), HasSubstr("Debian package ffmpeg")));
  EXPECT_FALSE(fs::exists(dir / "m.mp4"));
}

TEST(Movie, AFailingFfmpegIsAnErrorAndLeavesNoFile) {
  const fs::path dir = testing::make_results_dir("movie_failing_ffmpeg");
  MovieOptions options;
  options.panel_width = 64;
  options.panel_height = 64;
  options.encoder.ffmpeg = "/bin/false";
  try {
    write_movie(dir, dir / "m.mp4", options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.mp4"));
    EXPECT_THAT(e.what(), HasSubstr("/bin/false"));
  }
  EXPECT_FALSE(fs::exists(dir / "m.mp4"));
  EXPECT_FALSE(fs::exists(dir / "m.mp4.partial.mp4"));
}

TEST(Movie, BadOptionsAreErrorsNamingTheValue) {
  const fs::path dir = testing::make_results_dir("movie_bad_options");
  MovieOptions options;
  options.speed = 0.0;
  EXPECT_THROW(write_movie(dir, dir / "m.mp4", options), Error);
  options.speed = 1.0;
  options.panel_width = 241;
  EXPECT_THROW(write_movie(dir, dir / "m.mp4", options), Error);
  EXPECT_THROW(write_movie(dir / "absent", dir / "m.mp4"), Error);
}

}  // namespace
}  // namespace wbtune::report
