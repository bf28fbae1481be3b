// End-to-end: a synthetic results directory in, figures and report.html out.
#include "png_check.hpp"
#include "../common/expect_error.hpp"
#include "results_fixture.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/png_image.hpp"
#include "wbtune/report/results_reader.hpp"
#include "wbtune/report/write_report.hpp"

#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace wbtune::report {
namespace {
namespace fs = std::filesystem;
using testing::FixtureOptions;
using testing::make_results_dir;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}


TEST(WriteReport, WritesEveryFigureAsAValidNonBlankPngOfTheExpectedSize) {
  const fs::path dir = make_results_dir("all_figures");
  ReportOptions options;
  const ReportResult result = write_report(dir, options);
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();

  const int strip_width = 4 * options.snapshot_width + 3 * 4;  // four snapshot times, 4-pixel gaps
  const std::map<std::string, std::pair<int, int>> expected{
      {"trajectory.png", {options.plot_width, 0}},
      {"snapshots_nominal.png", {strip_width, options.snapshot_height}},
      {"snapshots_optimized.png", {strip_width, options.snapshot_height}},
      {"surrogate.png", {options.plot_width + 300, options.plot_height}},
      {"cost.png", {options.plot_width, options.plot_height}}};
  std::set<std::string> produced;
  for (const Figure& f : result.figures) produced.insert(f.file);
  for (const auto& [file, size] : expected) {
    SCOPED_TRACE(file);
    EXPECT_TRUE(produced.count(file));
    const testing::PngHeader header = testing::read_png_header(dir / file);
    ASSERT_TRUE(header.valid);
    EXPECT_EQ(header.width, static_cast<std::uint32_t>(size.first));
    if (file != "trajectory.png") {
      EXPECT_EQ(header.height, static_cast<std::uint32_t>(size.second));
    }
    const RgbImage image = read_png(dir / file);
    EXPECT_EQ(image.width, size.first);
    EXPECT_GT(testing::grey_variance(image), 100.0);
  }
}

TEST(WriteReport, HtmlLinksEveryFigureListsEveryTrialAndShowsTheOutcome) {
  const fs::path dir = make_results_dir("html");
  const ReportResult result = write_report(dir, {.snapshot_width = 200, .snapshot_height = 260});
  EXPECT_EQ(result.html, dir / "report.html");
  const std::string html = read_text(dir / "report.html");
  ASSERT_EQ(result.figures.size(), 5u);
  for (const Figure& f : result.figures) {
    EXPECT_THAT(html, HasSubstr("<img src=\"" + f.file + "\"")) << f.file;
    EXPECT_TRUE(fs::exists(dir / f.file)) << f.file;
    EXPECT_THAT(html, HasSubstr(f.caption.substr(0, 20)));
  }
  // Self-contained: no external stylesheet, script or font.
  EXPECT_THAT(html, ::testing::Not(HasSubstr("http")));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("<script")));
  const TrialHistory log = read_trials(dir);
  ASSERT_EQ(log.trials.size(), 8u);
  for (const TrialRecord& r : log.trials) EXPECT_THAT(html, HasSubstr("id=\"trial-" + std::to_string(r.trial) + "\""));
  // Failure reasons are listed, escaped.
  EXPECT_THAT(html, HasSubstr("hand stuck under the &lt;plate&gt;"));
  EXPECT_THAT(html, HasSubstr("goal not reached in 10 s"));
  // Goal error at the end and closest approach, in millimetres: trial 2 ended 120 mm short
  // after coming within 52 mm.
  EXPECT_THAT(html, HasSubstr("<td class=num>120.0 mm</td><td class=num>52.0 mm</td>"));
  EXPECT_THAT(html, HasSubstr("obstacle_avoidance"));
  EXPECT_THAT(html, HasSubstr("paper"));
  EXPECT_THAT(html, HasSubstr("z&#39; = 0.114 m"));  // the optimised omega with its name and unit
  EXPECT_THAT(html, HasSubstr("100.0 mm"));           // nominal goal error
  EXPECT_THAT(html, HasSubstr("20.1 s"));             // wall time
  EXPECT_THAT(html, HasSubstr("BO update time"));
  // The failure classifier's prediction per trial, flagged when no candidate met the bound.
  EXPECT_THAT(html, HasSubstr("<th>predicted risk</th>"));
  EXPECT_THAT(html, HasSubstr("<td class=num>12 %</td></tr>"));  // 12.5 %, rounded to even
  EXPECT_THAT(html, HasSubstr("title=\"no candidate met the bound: the least risky point\">38 %</span>"));
  EXPECT_THAT(html, HasSubstr("<dt>failed trials over the run</dt><dd>0 falls, 0 QP failures, 6 other</dd>"));
}

TEST(WriteReport, HalfWrittenLastTrialLineIsSkippedAndReported) {
  const fs::path dir = make_results_dir("html_half_line", {.half_written_last_line = true});
  const ReportResult result = write_report(dir, {.snapshots = false});
  const std::string html = read_text(result.html);
  EXPECT_THAT(html, HasSubstr("id=\"trial-7\""));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("id=\"trial-8\"")));
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_THAT(result.warnings[0], HasSubstr("line 9"));
  EXPECT_THAT(html, HasSubstr("half-written"));
}

TEST(WriteReport, MissingOptionalFilesLeaveTheirFiguresOutWithWarnings) {
  const fs::path dir = make_results_dir("missing_optional", {.surrogate = false, .qpos = false, .trial_csv = false});
  fs::remove(dir / "trials.jsonl");
  const ReportResult result = write_report(dir);
  EXPECT_TRUE(result.figures.empty());
  const std::string all = [&] {
    std::string s;
    for (const auto& w : result.warnings) s += w + "\n";
    return s;
  }();
  EXPECT_THAT(all, HasSubstr("surrogate.json"));
  EXPECT_THAT(all, HasSubstr("trial_0000.csv"));
  EXPECT_THAT(all, HasSubstr("trial_0000_qpos.csv"));
  EXPECT_THAT(all, HasSubstr("trial_0007_qpos.csv"));
  EXPECT_THAT(all, HasSubstr("trials.jsonl"));
  const std::string html = read_text(result.html);
  EXPECT_THAT(html, ::testing::Not(HasSubstr("<img")));
  EXPECT_THAT(html, HasSubstr("No trials recorded"));
}

// Issue 27: the report warns of a missing surrogate.json for every BO run as a real run names
// its optimiser ("bo-paper", "bo-default"; the check once compared the name with "bo" and never
// fired), and for no optimiser without a surrogate.
TEST(WriteReport, AMissingSurrogateIsWarnedAboutForEveryBoRunAsRealRunsNameThem) {
  struct Run {
    const char* optimizer;
    const char* preset;
    bool warned;
  };
  for (const Run& run : {Run{"bo-paper", "paper", true}, Run{"bo-default", "default", true}, Run{"random", "", false},
                         Run{"cmaes", "", false}}) {
    const fs::path dir = make_results_dir(std::string("surrogate_warning_") + run.optimizer,
                                          {.surrogate = false, .qpos = false, .trial_csv = false});
    record::RunSummary summary = read_summary(dir);
    summary.optimizer = run.optimizer;
    summary.preset = run.preset;
    record::write_run_summary(dir / "summary.json", summary);
    const std::vector<std::string> warnings = write_report(dir, {.snapshots = false}).warnings;
    const bool warned = std::any_of(warnings.begin(), warnings.end(),
                                    [](const std::string& w) { return w.find("no surrogate.json") != std::string::npos; });
    EXPECT_EQ(warned, run.warned) << run.optimizer;
  }
}

TEST(WriteReport, FourDimensionalOmegaGivesASliceThroughTheOptimum) {
  const fs::path dir = make_results_dir("slice", {.omega_dims = 4, .qpos = false});
  const ReportResult result = write_report(dir, {.snapshots = false});
  const auto surrogate = std::find_if(result.figures.begin(), result.figures.end(),
                                      [](const Figure& f) { return f.file == "surrogate.png"; });
  ASSERT_NE(surrogate, result.figures.end());
  EXPECT_THAT(surrogate->caption, HasSubstr("slice through the optimum at w_2 = 0.27, w_3 = 0.37"));
  EXPECT_THAT(read_text(dir / "report_files" / "surrogate.gp"), HasSubstr("slice through the optimum"));
  EXPECT_GT(testing::grey_variance(read_png(dir / "surrogate.png")), 100.0);
}

TEST(WriteReport, DefaultCameraIsUsedWhenTheSummaryHasNone) {
  const fs::path dir = make_results_dir("default_camera", {.surrogate = false, .trial_csv = false});
  nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  summary.erase("camera");
  summary.erase("snapshot_times");
  std::ofstream(dir / "summary.json") << summary.dump();
  const ReportResult result = write_report(dir, {.plots = false, .snapshot_width = 200, .snapshot_height = 260});
  ASSERT_EQ(result.figures.size(), 2u);
  const RgbImage strip = read_png(dir / "snapshots_nominal.png");
  EXPECT_EQ(strip.width, 4 * 200 + 3 * 4);  // four evenly spaced default times
  EXPECT_GT(testing::grey_variance(strip), 100.0);
}

// A scenario without report.camera writes "camera": {} (and one with some keys, only those):
// each missing key comes from the view that frames the robot, so an empty camera renders the
// strip of no camera at all, pixel for pixel, and a camera giving the default framing's own
// azimuth and elevation does too, while another azimuth changes the picture.
TEST(WriteReport, CameraKeysTheSummaryLacksComeFromTheDefaultView) {
  const auto strip_with_camera = [](const std::string& name, const std::optional<nlohmann::json>& camera) {
    const fs::path dir = make_results_dir(name, {.surrogate = false, .trial_csv = false});
    nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
    summary.erase("camera");
    if (camera) summary["camera"] = *camera;
    std::ofstream(dir / "summary.json") << summary.dump();
    const ReportResult result = write_report(dir, {.plots = false, .snapshot_width = 120, .snapshot_height = 160});
    EXPECT_EQ(result.figures.size(), 2u) << name;
    return read_png(dir / "snapshots_nominal.png");
  };
  const RgbImage none = strip_with_camera("camera_none", std::nullopt);
  const RgbImage empty = strip_with_camera("camera_empty", nlohmann::json::object());
  const RgbImage same_angles = strip_with_camera("camera_same_angles", nlohmann::json{{"azimuth", 150}, {"elevation", -15}});
  const RgbImage side = strip_with_camera("camera_side", nlohmann::json{{"azimuth", 90}});
  ASSERT_GT(testing::grey_variance(none), 100.0);
  EXPECT_EQ(empty.pixels, none.pixels);
  EXPECT_EQ(same_angles.pixels, none.pixels);
  ASSERT_EQ(side.pixels.size(), none.pixels.size());
  EXPECT_NE(side.pixels, none.pixels);
}

TEST(WriteReport, TrajectoryFigureShowsTheMovingCoordinateAndTheGoal) {
  const fs::path dir = make_results_dir("trajectory_content", {.surrogate = false, .qpos = false});
  write_report(dir, {.snapshots = false});
  const std::string script = read_text(dir / "report_files" / "trajectory.gp");
  // The fixture's reference moves only in z: x and y panels would carry no information.
  EXPECT_THAT(script, HasSubstr("z_ref nominal"));
  EXPECT_THAT(script, HasSubstr("z_real optimised"));
  EXPECT_THAT(script, ::testing::Not(HasSubstr("x_ref")));
  EXPECT_THAT(script, ::testing::Not(HasSubstr("y_ref")));
  // Without a goal in summary.json the goal is the optimised reference's final point.
  const CsvTable optimized = read_csv(dir / "trial_0007.csv");
  char goal[64];
  std::snprintf(goal, sizeof goal, "%.10g with lines", optimized.rows.back()[optimized.column("ref_z")]);
  EXPECT_THAT(script, HasSubstr(goal));
}

TEST(WriteReport, CostFigureBestSoFarIsTheRunningMinimum) {
  const fs::path dir = make_results_dir("cost_content", {.surrogate = false, .qpos = false, .trial_csv = false});
  write_report(dir, {.snapshots = false});
  const TrialHistory log = read_trials(dir);
  std::ifstream best(dir / "report_files" / "cost_best.dat");
  double running = 1e300;
  for (const TrialRecord& r : log.trials) {
    int trial = -1;
    double value = 0.0;
    ASSERT_TRUE(best >> trial >> value);
    running = std::min(running, r.cost.j_T_normalised.value());
    EXPECT_EQ(trial, r.trial);
    EXPECT_NEAR(value, running, 1e-9 * running);
  }
  // One trial (7) succeeded; the other seven are in the failure set.
  std::ifstream success(dir / "report_files" / "cost_success.dat"), failure(dir / "report_files" / "cost_failure.dat");
  const auto lines = [](std::ifstream& in) {
    int n = 0;
    for (std::string line; std::getline(in, line);) n += !line.empty();
    return n;
  };
  EXPECT_EQ(lines(success), 1);
  EXPECT_EQ(lines(failure), 7);
}

TEST(WriteReport, BadDirectoriesAreClearErrors) {
  EXPECT_THAT(error_of([] { write_report("/nonexistent/wbtune/results"); }),
              AllOf(HasSubstr("/nonexistent/wbtune/results"), HasSubstr("does not exist")));
  const fs::path file = fs::temp_directory_path() / "wbtune_report_a_file";
  std::ofstream(file) << "x";
  EXPECT_THAT(error_of([&] { write_report(file); }), HasSubstr("is not a directory"));
  const fs::path empty = fs::temp_directory_path() / "wbtune_report_empty_dir";
  fs::create_directories(empty);
  EXPECT_THAT(error_of([&] { write_report(empty); }), HasSubstr("no summary.json"));
  // A results directory where report.html cannot be written (root ignores permission bits,
  // so a directory sits where the file should go).
  const fs::path dir = make_results_dir("unwritable", {.surrogate = false, .qpos = false, .trial_csv = false});
  fs::create_directories(dir / "report.html");
  EXPECT_THAT(error_of([&] { write_report(dir, {.plots = false}); }),
              AllOf(HasSubstr("cannot write"), HasSubstr((dir / "report.html").string())));
}

TEST(WriteReport, MissingGnuplotIsAClearError) {
  const fs::path dir = make_results_dir("no_gnuplot", {.qpos = false});
  EXPECT_THAT(error_of([&] { write_report(dir, {.snapshots = false, .gnuplot = "wbtune-no-such-gnuplot"}); }),
              AllOf(HasSubstr("wbtune-no-such-gnuplot"), HasSubstr("gnuplot-nox")));
}

TEST(WriteReport, FailingGnuplotReportsItsOutput) {
  const fs::path dir = make_results_dir("gnuplot_fails", {.qpos = false});
  // `false` runs and exits with status 1 like a gnuplot that rejects its script.
  EXPECT_THAT(error_of([&] { write_report(dir, {.snapshots = false, .gnuplot = "false"}); }),
              AllOf(HasSubstr("gnuplot failed"), HasSubstr("exit status 1"), HasSubstr(".gp")));
}

}  // namespace
}  // namespace wbtune::report
