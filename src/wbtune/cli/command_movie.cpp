// `wbtune movie DIR [--trials 0,5] --out FILE.mp4 [--speed X]`: trials of a results directory
// rendered off-screen side by side and encoded by ffmpeg (report/movie.hpp).
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/report/movie.hpp"

#include <cmath>
#include <iostream>

namespace {

struct MovieArgs {
  std::string dir, out, trials;
  double speed = 1.0;
  double fps = 30.0;
  int width = 480, height = 540;
  std::string ffmpeg = "ffmpeg";
};

// "0,5" -> {0, 5}: whole numbers >= 0; the message names the flag and the bad entry.
std::vector<int> parse_trials(const std::string& text) {
  const Eigen::VectorXd values = wbtune::cli::parse_number_list("--trials", text);
  std::vector<int> trials;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (values(i) < 0 || values(i) > 1e9 || values(i) != std::floor(values(i)))
      throw wbtune::Error("--trials " + text + ": value " + std::to_string(i + 1) + " is not a trial number (a whole number >= 0)");
    trials.push_back(static_cast<int>(values(i)));
  }
  return trials;
}

const wbtune::cli::RegisterCommand movie_command{{
    "", "movie", "Render trials of a results directory side by side into an MP4 movie (needs ffmpeg)",
    [](CLI::App& app) {
      static MovieArgs args;
      app.add_option("DIR", args.dir, "Results directory (summary.json, trial_NNNN_qpos.csv)")->required();
      app.add_option("--out", args.out, "Movie file to write (.mp4)")->required();
      app.add_option("--trials", args.trials, "Trials to show side by side, comma separated (default: nominal and optimised)");
      app.add_option("--speed", args.speed, "Simulated seconds per second of movie (1 = real time)")->capture_default_str();
      app.add_option("--fps", args.fps, "Frames per second")->capture_default_str();
      app.add_option("--width", args.width, "Pixels per trial panel (even)")->capture_default_str();
      app.add_option("--height", args.height, "Pixels per trial panel (even)")->capture_default_str();
      app.add_option("--ffmpeg", args.ffmpeg, "ffmpeg executable (looked up in PATH)")->capture_default_str();
      app.callback([] {
        wbtune::report::MovieOptions options;
        if (!args.trials.empty()) options.trials = parse_trials(args.trials);
        options.speed = args.speed;
        options.panel_width = args.width;
        options.panel_height = args.height;
        options.encoder.fps = args.fps;
        options.encoder.ffmpeg = args.ffmpeg;
        wbtune::report::MovieResult movie;
        try {
          movie = wbtune::report::write_movie(args.dir, args.out, options);
        } catch (const wbtune::Error& e) {
          const std::string what = e.what();
          if (!args.trials.empty() && what.rfind("trial ", 0) == 0) throw wbtune::Error("--trials " + args.trials + ": " + what);
          throw;
        }
        const std::string shown = wbtune::joined(movie.trials);
        std::cout << "movie: wrote " << movie.file.string() << " (trials " << shown << ", " << movie.frames << " frames, "
                  << movie.width << " x " << movie.height << ", " << movie.duration_s << " s of movie for " << movie.sim_s
                  << " s simulated) in " << movie.wall_s << " s\n";
      });
    }}};

}  // namespace
