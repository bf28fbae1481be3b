#include "wbtune/report/movie.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/report/camera_view.hpp"
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/offscreen_renderer.hpp"
#include "wbtune/report/results_reader.hpp"
#include "wbtune/report/snapshot_strip.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <regex>

namespace wbtune::report {
namespace fs = std::filesystem;

namespace {

constexpr int kGap = 4;             // pixels between panels
constexpr int kMaxPanels = 4;
constexpr long kMaxFrames = 200000;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// One trial's poses and where the movie is in them.
struct Panel {
  int trial = 0;
  std::string label;
  CsvTable table;
  QposColumns columns;
  std::size_t row = 0;  // the row shown last; frames only move forward in time
  // Once the trial has ended every later frame shows the same picture (last pose, same
  // caption): it is drawn once. A successful trial often ends long before the other one.
  std::optional<RgbImage> ended_picture;
};

void check_options(const MovieOptions& options) {
  if (!(std::isfinite(options.speed) && options.speed > 0.0 && options.speed <= 1000.0))
    throw Error("movie speed must be a number in (0, 1000] (simulated seconds per movie second), got " +
                number_text(options.speed));
  if (options.panel_width < 16 || options.panel_height < 16 || options.panel_width % 2 || options.panel_height % 2)
    throw Error("movie panel size must be even and at least 16 x 16 pixels, got " + std::to_string(options.panel_width) + " x " +
                std::to_string(options.panel_height));
  if (options.trials.size() > static_cast<std::size_t>(kMaxPanels))
    throw Error("a movie shows at most " + std::to_string(kMaxPanels) + " trials side by side, got " +
                std::to_string(options.trials.size()) + " (" + joined(options.trials) + ")");
}

// The trials to show: as asked (each must have a qpos log), else nominal and optimised.
std::vector<int> choose_trials(const fs::path& dir, const Summary& summary, const MovieOptions& options,
                               const std::vector<int>& logged) {
  std::vector<int> trials = options.trials;
  if (trials.empty()) {
    trials.push_back(summary.nominal.trial);
    if (summary.optimized.trial != summary.nominal.trial) trials.push_back(summary.optimized.trial);
  }
  for (const int trial : trials)
    if (!std::binary_search(logged.begin(), logged.end(), trial))
      throw Error("trial " + std::to_string(trial) + ": " + dir.string() + " has no " +
                  trial_qpos_csv_path(dir, std::max(trial, 0)).filename().string() +
                  (trial < 0 ? " (trial numbers start at 0)" : "") + "; trials with qpos logs: " + joined(logged));
  return trials;
}

std::string panel_label(const Summary& summary, int trial) {
  if (trial == summary.nominal.trial) return "nominal (trial " + std::to_string(trial) + ")";
  if (trial == summary.optimized.trial) return "optimised (trial " + std::to_string(trial) + ")";
  return "trial " + std::to_string(trial);
}

std::unique_ptr<mjModel, ModelDeleter> load_scene(const fs::path& dir, const Summary& summary) {
  if (summary.scene_model.empty())
    throw Error((dir / "summary.json").string() + ": field 'scene_model' is empty: no scene to render the movie in");
  fs::path scene = summary.scene_model;
  if (scene.is_relative()) scene = dir / scene;
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> model(mj_loadXML(scene.c_str(), nullptr, error, sizeof error));
  if (!model) throw Error("cannot load scene model " + scene.string() + " (summary.json field 'scene_model'): " + error);
  return model;
}

// Advances the panel to the row nearest to time t (or its last row) and poses `data` there.
void pose_panel(Panel& panel, const mjModel& model, mjData& data, double t) {
  const auto time_of = [&](std::size_t r) { return panel.table.rows[r][panel.columns.time]; };
  while (panel.row + 1 < panel.table.rows.size() && std::abs(time_of(panel.row + 1) - t) <= std::abs(time_of(panel.row) - t))
    ++panel.row;
  apply_row(model, data, panel.columns, panel.table.rows[panel.row]);
}

RgbImage render_frame(OffscreenRenderer& renderer, const mjModel& model, mjData& data, std::vector<Panel>& panels,
                      const CameraView& camera, double t, double speed) {
  const int n = static_cast<int>(panels.size());
  RgbImage frame(n * renderer.width() + (n - 1) * kGap, renderer.height(), 40);
  for (int k = 0; k < n; ++k) {
    Panel& panel = panels[static_cast<std::size_t>(k)];
    const int x = k * (renderer.width() + kGap);
    if (panel.ended_picture) {
      frame.paste(*panel.ended_picture, x, 0);
      continue;
    }
    pose_panel(panel, model, data, t);
    const double shown = panel.table.rows[panel.row][panel.columns.time];
    const bool ended = panel.row + 1 == panel.table.rows.size() && t > shown + 1e-9;
    char caption[96];
    if (speed == 1.0)
      std::snprintf(caption, sizeof caption, "t = %.2f s%s", shown, ended ? " (ended)" : "");
    else
      std::snprintf(caption, sizeof caption, "t = %.2f s%s  x%.3g", shown, ended ? " (ended)" : "", speed);
    RgbImage picture = renderer.render(data, camera, panel.label, caption);
    frame.paste(picture, x, 0);
    if (ended) panel.ended_picture = std::move(picture);
  }
  return frame;
}

}  // namespace

void use_movie_quality(mjModel& model) {
  model.vis.quality.offsamples = 0;
  for (int i = 0; i < model.nlight; ++i) model.light_castshadow[i] = 0;
}

std::vector<int> trials_with_qpos_logs(const fs::path& dir) {
  static const std::regex name(R"(trial_(\d{4,})_qpos\.csv)");
  std::vector<int> trials;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    std::smatch match;
    const std::string file = entry.path().filename().string();
    if (std::regex_match(file, match, name) && match[1].length() <= 9) trials.push_back(std::stoi(match[1]));
  }
  std::sort(trials.begin(), trials.end());
  return trials;
}

MovieResult write_movie(const fs::path& dir, const fs::path& file, const MovieOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw Error("results directory " + dir.string() + " does not exist");
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + " is not a directory (expected a results directory)");
  const std::vector<int> logged = trials_with_qpos_logs(dir);
  if (logged.empty())
    throw Error(dir.string() + ": no trial_NNNN_qpos.csv pose logs to render (wbtune optimize and rollout write one per trial)");
  const Summary summary = read_summary(dir);
  const std::vector<int> trials = choose_trials(dir, summary, options, logged);

  std::unique_ptr<mjModel, ModelDeleter> model = load_scene(dir, summary);
  use_movie_quality(*model);
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
  std::vector<Panel> panels;
  double sim_end = 0.0;
  for (const int trial : trials) {
    Panel panel;
    panel.trial = trial;
    panel.label = panel_label(summary, trial);
    panel.table = read_csv(trial_qpos_csv_path(dir, trial));
    panel.columns = map_qpos_columns(*model, panel.table);
    sim_end = std::max(sim_end, panel.table.rows.back()[panel.columns.time]);
    panels.push_back(std::move(panel));
  }
  // As the snapshots: the robot framed as it stands at the start of the first trial.
  const CameraView camera = run_camera(summary.camera, *model, *data, panels.front().columns, panels.front().table.rows.front());

  OffscreenRenderer renderer(*model, options.panel_width, options.panel_height);
  if (summary.goal) renderer.set_markers({{.position = *summary.goal}});
  const double fps = options.encoder.fps;
  const long frames = static_cast<long>(std::floor(sim_end / options.speed * fps + 1e-9)) + 1;
  if (frames > kMaxFrames)
    throw Error("the movie would have " + std::to_string(frames) + " frames (" + number_text(sim_end) + " s at speed " +
                number_text(options.speed) + "); at most " + std::to_string(kMaxFrames) + ": raise the speed");
  const int n = static_cast<int>(panels.size());
  FfmpegEncoder encoder(file, n * options.panel_width + (n - 1) * kGap, options.panel_height, options.encoder);
  for (long k = 0; k < frames; ++k)
    encoder.write(render_frame(renderer, *model, *data, panels, camera, static_cast<double>(k) * options.speed / fps, options.speed));
  encoder.finish();

  MovieResult result;
  result.file = file;
  result.trials = trials;
  result.width = n * options.panel_width + (n - 1) * kGap;
  result.height = options.panel_height;
  result.frames = static_cast<int>(frames);
  result.duration_s = static_cast<double>(frames) / fps;
  result.sim_s = sim_end;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace wbtune::report
