#include "wbtune/report/write_report.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/report/camera_view.hpp"
#include "wbtune/report/cost_figure.hpp"
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/html_report.hpp"
#include "wbtune/report/movie.hpp"
#include "wbtune/report/offscreen_renderer.hpp"
#include "wbtune/report/results_reader.hpp"
#include "wbtune/report/snapshot_strip.hpp"
#include "wbtune/report/surrogate_figure.hpp"
#include "wbtune/report/text_file.hpp"
#include "wbtune/report/trajectory_figure.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <memory>

namespace wbtune::report {
namespace fs = std::filesystem;

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Four evenly spaced times over the trial when summary.json names none.
std::vector<double> default_snapshot_times(const CsvTable& table) {
  const std::size_t t = table.column(trial_log::kTime);
  const double start = table.rows.front()[t], end = table.rows.back()[t];
  std::vector<double> times;
  for (int k = 0; k < 4; ++k) times.push_back(start + (end - start) * k / 3.0);
  return times;
}

void write_snapshots(const fs::path& dir, const Summary& summary, const ReportOptions& options,
                     std::vector<Figure>& figures, std::vector<std::string>& warnings) {
  if (summary.scene_model.empty()) {
    warnings.push_back("summary.json names no scene_model: snapshots omitted");
    return;
  }
  fs::path scene = summary.scene_model;
  if (scene.is_relative()) scene = dir / scene;
  if (!fs::exists(scene)) {
    warnings.push_back("scene model " + scene.string() + " (summary.json field 'scene_model') does not exist: snapshots omitted");
    return;
  }
  struct Trial {
    const char* label;
    const char* file;
    const TrialOutcome* outcome;
  };
  std::vector<std::pair<Trial, CsvTable>> tables;
  for (const Trial& trial : {Trial{"nominal", "snapshots_nominal.png", &summary.nominal},
                             Trial{"optimised", "snapshots_optimized.png", &summary.optimized}}) {
    const fs::path csv = trial_qpos_csv_path(dir, trial.outcome->trial);
    if (!fs::exists(csv)) {
      warnings.push_back("no " + csv.filename().string() + ": " + trial.label + " snapshots omitted");
      continue;
    }
    tables.emplace_back(trial, read_csv(csv));
  }
  if (tables.empty()) return;

  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> model(mj_loadXML(scene.c_str(), nullptr, error, sizeof error));
  if (!model) throw Error("cannot load scene model " + scene.string() + " (summary.json field 'scene_model'): " + error);
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
  OffscreenRenderer renderer(*model, options.snapshot_width, options.snapshot_height);

  std::optional<CameraView> camera;
  for (const auto& [trial, table] : tables) {
    const QposColumns columns = map_qpos_columns(*model, table);
    if (!camera) camera = run_camera(summary.camera, *model, *data, columns, table.rows.front());  // the same for every strip
    const std::vector<double> times =
        summary.snapshot_times.empty() ? default_snapshot_times(table) : summary.snapshot_times;
    const std::string title = std::string(trial.label) + " (trial " + std::to_string(trial.outcome->trial) + ")";
    write_png(dir / trial.file, render_snapshot_strip(renderer, *model, *data, table, times, *camera, title));
    Figure figure;
    figure.file = trial.file;
    figure.title = "Snapshots, " + std::string(trial.label) + " trial " + std::to_string(trial.outcome->trial);
    std::string when;
    for (const double t : times) {
      char text[32];
      std::snprintf(text, sizeof text, "%s%.2f", when.empty() ? "" : ", ", t);
      when += text;
    }
    figure.caption = "The robot in the " + std::string(trial.label) + " trial " + std::to_string(trial.outcome->trial) +
                     (trial.outcome->success ? " (goal reached)" : " (goal not reached)") + " at t = " + when +
                     " s (nearest control step shown under each frame), rendered off-screen with MuJoCo from " +
                     table.file.filename().string() + ".";
    figures.push_back(figure);
  }
}

}  // namespace

ReportResult write_report(const fs::path& dir_argument, const ReportOptions& options) {
  if (!fs::exists(dir_argument)) throw Error("results directory " + dir_argument.string() + " does not exist");
  if (!fs::is_directory(dir_argument)) throw Error(dir_argument.string() + " is not a directory (expected a results directory)");
  // gnuplot runs in report_files/, so every path it is given must be absolute.
  const fs::path dir = fs::absolute(dir_argument).lexically_normal();

  ReportResult result;
  const Summary summary = read_summary(dir);
  TrialHistory log = read_trials(dir);
  result.warnings = log.warnings;
  const std::optional<SurrogateGrid> surrogate = read_surrogate(dir);

  FigureContext context;
  context.dir = dir;
  context.work_dir = dir / "report_files";
  context.gnuplot = options.gnuplot;
  context.width = options.plot_width;
  context.height = options.plot_height;
  std::error_code ec;
  fs::create_directories(context.work_dir, ec);
  if (ec || !fs::is_directory(context.work_dir))
    throw Error("cannot create " + context.work_dir.string() + " (is the results directory writable?): " + ec.message());

  std::vector<Figure> plots;
  if (options.plots) {
    const fs::path nominal_csv = trial_csv_path(dir, summary.nominal.trial);
    const fs::path optimized_csv = trial_csv_path(dir, summary.optimized.trial);
    if (fs::exists(nominal_csv) && fs::exists(optimized_csv)) {
      plots.push_back(write_trajectory_figure(context, summary, read_csv(nominal_csv), read_csv(optimized_csv)));
    } else {
      result.warnings.push_back("no " + (fs::exists(nominal_csv) ? optimized_csv : nominal_csv).filename().string() +
                                ": trajectory figure omitted");
    }
  }
  if (options.snapshots) write_snapshots(dir, summary, options, result.figures, result.warnings);
  if (fs::exists(dir / kNominalVsOptimisedMovie))  // written by `wbtune movie` or `optimize` (report/movie.hpp)
    result.figures.push_back({kNominalVsOptimisedMovie, "Movie, nominal and optimised trials",
                              "The trials side by side in real time, rendered off-screen with MuJoCo from their qpos logs; "
                              "the green sphere marks the goal, the time under each panel is the simulated time shown."});
  if (options.plots) {
    if (surrogate) plots.push_back(write_surrogate_figure(context, summary, *surrogate));
    // Asked of the summary, not of the optimiser's name (a BO run names itself "bo-PRESET").
    else if (summary.surrogate_expected()) result.warnings.push_back("no surrogate.json: surrogate figure omitted");
    const bool any_cost = std::any_of(log.trials.begin(), log.trials.end(), [](const TrialRecord& r) {
      return r.cost.j_T_normalised || r.cost.j_T;
    });
    if (any_cost) plots.push_back(write_cost_figure(context, summary, log));
    else if (!log.trials.empty()) result.warnings.push_back("no trial in trials.jsonl has a cost: cost figure omitted");
  }
  // Trajectory first, then the snapshots that show it, then the optimiser's view.
  if (!plots.empty() && plots.front().file == "trajectory.png") {
    result.figures.insert(result.figures.begin(), plots.front());
    plots.erase(plots.begin());
  }
  result.figures.insert(result.figures.end(), plots.begin(), plots.end());

  result.html = dir / "report.html";
  write_text_file(result.html, render_html(summary, log, result.figures, result.warnings));
  return result;
}

}  // namespace wbtune::report
