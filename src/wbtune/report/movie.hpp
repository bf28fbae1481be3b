#pragma once
// Movies of trials without re-simulating: the poses of trial_NNNN_qpos.csv (as the snapshots,
// snapshot_strip.hpp) rendered off-screen with MuJoCo, one panel per trial side by side, each
// captioned with its trial and the simulated time shown, the goal of summary.json marked as a
// green sphere, encoded to H.264 MP4 by ffmpeg (ffmpeg_encoder.hpp). Frame k shows simulated
// time k * speed / fps; a trial that ended earlier holds its last pose ("ended").
#include "wbtune/report/ffmpeg_encoder.hpp"

#include <mujoco/mujoco.h>

#include <filesystem>
#include <string>
#include <vector>

namespace wbtune::report {

struct MovieOptions {
  std::vector<int> trials;  // empty: the nominal and the optimised trial of summary.json
  double speed = 1.0;       // simulated seconds per second of movie (1 = real time)
  int panel_width = 480;    // pixels per trial panel, even
  int panel_height = 540;
  EncoderSettings encoder;  // ffmpeg executable, frame rate, quality
};

struct MovieResult {
  std::filesystem::path file;
  std::vector<int> trials;
  int width = 0, height = 0;
  int frames = 0;
  double duration_s = 0.0;   // of the movie
  double sim_s = 0.0;        // simulated time covered
  double wall_s = 0.0;       // rendering and encoding
};

// The movie file `optimize` writes into its results directory.
inline constexpr const char* kNominalVsOptimisedMovie = "nominal_vs_optimised.mp4";

// What a movie changes in its copy of the scene model to render fast enough (OSMesa renders
// on the CPU): no multisample anti-aliasing, no shadows (measured: about 3 to 5 times faster per
// frame than the snapshots' settings on the iCub scene).
void use_movie_quality(mjModel& model);

// Trial numbers that have a trial_NNNN_qpos.csv in dir, ascending.
std::vector<int> trials_with_qpos_logs(const std::filesystem::path& dir);

// Reads dir/summary.json (scene model, camera, goal, which trials are nominal and optimised)
// and the trials' qpos logs; writes `file`. Throws wbtune::Error naming the folder, trial,
// file or option for a missing folder, a folder without qpos logs, a trial without one, bad
// options, a scene model that does not load, or ffmpeg missing or failing.
MovieResult write_movie(const std::filesystem::path& dir, const std::filesystem::path& file, const MovieOptions& options = {});

}  // namespace wbtune::report
