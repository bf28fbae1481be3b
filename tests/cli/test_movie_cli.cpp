// `wbtune movie` as a user runs it: a movie of a real rollout, and the bad inputs (a folder
// without pose logs, a trial that does not exist, ffmpeg not on PATH) with a clear message and
// exit status 2, leaving no movie file behind.
#include "wbtune_process.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

namespace wbtune::cli::testing {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kScenario = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml";

// One nominal rollout of the obstacle scenario, made once for the suite.
const fs::path& rollout_dir() {
  static const fs::path dir = [] {
    const fs::path work = fresh_dir("movie_rollout");
    const Finished done = run_wbtune({"rollout", kScenario, "--out", (work / "run").string()}, work);
    EXPECT_EQ(done.exit_code, 0) << done.err;
    return work / "run";
  }();
  return dir;
}

TEST(MovieCommand, WritesAnMp4OfTheRolloutAndSaysWhat) {
  const fs::path work = fresh_dir("movie_ok");
  const Finished done =
      run_wbtune({"movie", rollout_dir().string(), "--out", (work / "m.mp4").string(), "--speed", "4", "--width", "160",
                  "--height", "120"},
                 work);
  ASSERT_EQ(done.exit_code, 0) << done.err;
  // The nominal trial runs to the 10 s time limit (last control step at 9.99 s): at 4 x real
  // time and 30 fps, frames at 0, 4/30, ..., 74 x 4/30 s, i.e. 75.
  EXPECT_THAT(done.out, AllOf(HasSubstr("movie: wrote"), HasSubstr("trials 0,"), HasSubstr("75 frames"), HasSubstr("160 x 120")));
  std::ifstream movie(work / "m.mp4", std::ios::binary);
  char header[12] = {};
  movie.read(header, sizeof header);
  EXPECT_EQ(std::string(header + 4, 4), "ftyp");  // an MP4 (ISO base media) file
}

TEST(MovieCommand, AFolderWithoutPoseLogsIsAClearError) {
  const fs::path work = fresh_dir("movie_no_logs");
  const Finished done = run_wbtune({"movie", work.string(), "--out", (work / "m.mp4").string()}, work);
  EXPECT_EQ(done.exit_code, 2);
  EXPECT_THAT(done.err, AllOf(HasSubstr("wbtune: error: "), HasSubstr("no trial_NNNN_qpos.csv pose logs")));
  EXPECT_FALSE(fs::exists(work / "m.mp4"));
}

TEST(MovieCommand, ATrialThatDoesNotExistNamesTheFlagAndTheTrialsThatDo) {
  const fs::path work = fresh_dir("movie_bad_trial");
  const Finished done =
      run_wbtune({"movie", rollout_dir().string(), "--trials", "0,5", "--out", (work / "m.mp4").string()}, work);
  EXPECT_EQ(done.exit_code, 2);
  EXPECT_THAT(done.err, AllOf(HasSubstr("--trials 0,5: trial 5"), HasSubstr("trial_0005_qpos.csv"),
                              HasSubstr("trials with qpos logs: 0")));
  EXPECT_FALSE(fs::exists(work / "m.mp4"));
  const Finished negative =
      run_wbtune({"movie", rollout_dir().string(), "--trials", "-1", "--out", (work / "m.mp4").string()}, work);
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_THAT(negative.err, HasSubstr("--trials -1: value 1 is not a trial number"));
}

TEST(MovieCommand, FfmpegMissingFromPathIsAClearError) {
  const fs::path work = fresh_dir("movie_no_ffmpeg");
  fs::create_directories(work / "bin");  // a PATH with no ffmpeg
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (work / "bin").c_str(), 1);
  const Finished done = run_wbtune({"movie", rollout_dir().string(), "--out", (work / "m.mp4").string()}, work);
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(done.exit_code, 2);
  EXPECT_THAT(done.err, AllOf(HasSubstr("'ffmpeg' not found on PATH"), HasSubstr("Debian package ffmpeg")));
  EXPECT_FALSE(fs::exists(work / "m.mp4"));
}

}  // namespace
}  // namespace wbtune::cli::testing
