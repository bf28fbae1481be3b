// Results that are never silently lost, mixed or corrupted (issue 18 items 5, 7-10, 13, 14,
// 16, 17), against the real executable: a folder holding a run is refused unless resumed or
// overwritten; a full disk stops the run naming the file and the reason; a link in the folder
// is never followed; a resumed run refuses an edited scenario or edited records, rewrites CSV
// logs that are missing or short, and leaves a finished run as it is; the summary's result is
// the best trial observed; SIGTERM and SIGHUP stop a run like SIGINT, with exit status 130.
#include "wbtune_process.hpp"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <sys/mount.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace wbtune::cli::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Args = std::vector<std::string>;
using Clock = std::chrono::steady_clock;

const std::string kSource = WBTUNE_SOURCE_DIR;

// A shipped scenario copied into `dir` (model paths made absolute), with `from` replaced by `to`.
std::string scenario_copy(const fs::path& dir, const std::string& file, const std::string& from = "", const std::string& to = "") {
  std::string yaml = read_file(kSource + "/scenarios/" + file);
  const std::string relative = "../models/", absolute = kSource + "/models/";
  for (std::size_t at = yaml.find(relative); at != std::string::npos; at = yaml.find(relative, at + absolute.size()))
    yaml.replace(at, relative.size(), absolute);
  if (!from.empty()) {
    const std::size_t at = yaml.find(from);
    EXPECT_NE(at, std::string::npos) << "test bug: " << from;
    if (at != std::string::npos) yaml.replace(at, from.size(), to);
  }
  const fs::path path = dir / ("copy_" + file);
  std::ofstream(path) << yaml;
  return path.string();
}

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(read_file(file)); }

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file, std::ios::trunc);
  for (const std::string& line : lines) out << line << "\n";
}

void copy_run(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
  fs::remove(to / ".wbtune.lock");
}

TEST(ResultsFolder, ASecondRolloutIntoTheSameFolderIsRefusedUnlessOverwritten) {
  const fs::path dir = fresh_dir("safety_rollout"), out = dir / "out";
  const std::string scenario = kSource + "/scenarios/obstacle_avoidance.yaml";
  ASSERT_EQ(run_wbtune({"rollout", scenario, "--out", out.string()}, dir).exit_code, 0);
  const std::string before = read_file(out / "summary.json");
  const Finished again = run_wbtune({"rollout", scenario, "--out", out.string(), "--omega", "0.2,1.0"}, dir);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_THAT(again.err, HasSubstr("not empty"));
  EXPECT_EQ(read_file(out / "summary.json"), before) << "a refused run leaves the folder as it was";
  const Finished overwritten = run_wbtune({"rollout", scenario, "--out", out.string(), "--omega", "0.2,1.0", "--overwrite"}, dir);
  EXPECT_EQ(overwritten.exit_code, 0) << overwritten.err;
  EXPECT_NE(read_file(out / "summary.json"), before);
}

// Issue 18 item 16: the trial ends at its first control step; it is a failed trial, not an error.
TEST(ResultsFolder, ATrialEndingAtItsFirstStepIsRecordedAsAFailedTrial) {
  const fs::path dir = fresh_dir("safety_too_short");
  // The heavy-weight robot "falls" at once: its base starts below a fall height of 5 m.
  const std::string scenario = scenario_copy(dir, "heavy_weight.yaml", "  fall_height: 0.45\n", "  fall_height: 5.0\n");
  const Finished run = run_wbtune({"rollout", scenario, "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json trial = nlohmann::json::parse(lines_of(dir / "out" / "trials.jsonl").at(0));
  EXPECT_FALSE(trial["success"].get<bool>());
  EXPECT_THAT(trial["failure"].get<std::string>(), HasSubstr("too_short"));
  EXPECT_EQ(trial["cost"]["objective"].get<double>(), 10.0);
}

// Issue 18 item 17: a name that is not UTF-8 is written (with replacement characters), not an internal error.
TEST(ResultsFolder, ANonUtf8NameIsWrittenNotAnInternalError) {
  const fs::path dir = fresh_dir("safety_utf8");
  const std::string scenario = scenario_copy(dir, "obstacle_avoidance.yaml", "name: obstacle_avoidance", "name: \"caf\\xE9\"");
  const Finished run = run_wbtune({"rollout", scenario, "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json.tmp"));
}

// Issue 18 item 7: a full disk (a 128 kB tmpfs) stops the run with the file and the reason.
TEST(ResultsFolder, AFullDiskStopsTheRunNamingTheFileAndTheReason) {
  const fs::path dir = fresh_dir("safety_disk_full"), disk = dir / "disk";
  fs::create_directories(disk);
  if (mount("wbtune-test", disk.c_str(), "tmpfs", 0, "size=128k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno) << "); the disk-full test is skipped";
  const Finished run = run_wbtune({"rollout", kSource + "/scenarios/obstacle_avoidance.yaml", "--out", (disk / "out").string()}, dir);
  umount(disk.c_str());
  EXPECT_TRUE(run.exited);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr("trial_0000"));
  EXPECT_THAT(run.err, HasSubstr("No space left on device"));
}

// One finished run of the obstacle scenario stopped at 4 trials (issue 13 item 6b: trials 2 and 3 succeed).
class FinishedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, in parallel: each process makes its own run.
    dir_ = fresh_dir("safety_finished_" + std::to_string(getpid()));
    scenario_ = scenario_copy(dir_, "obstacle_avoidance.yaml");
    const Finished run = run_wbtune({"optimize", scenario_, "--out", (dir_ / "run").string(), "--max-trials", "4", "--no-report"}, dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    stdout_ = run.out;
  }
  Finished resume(const fs::path& out) const {
    return run_wbtune({"optimize", scenario_, "--out", out.string(), "--max-trials", "4", "--no-report", "--resume"}, dir_);
  }
  // A copy of the run with line `line` of trials.jsonl edited by `edit`.
  fs::path edited_copy(const std::string& name, std::size_t line, const std::function<void(nlohmann::json&)>& edit) const {
    const fs::path out = dir_ / name;
    copy_run(dir_ / "run", out);
    std::vector<std::string> lines = lines_of(out / "trials.jsonl");
    nlohmann::json j = nlohmann::json::parse(lines.at(line));
    edit(j);
    lines[line] = j.dump();
    write_lines(out / "trials.jsonl", lines);
    return out;
  }
  static fs::path dir_;
  static std::string scenario_, stdout_;
};
fs::path FinishedRun::dir_;
std::string FinishedRun::scenario_, FinishedRun::stdout_;

TEST_F(FinishedRun, TheResultIsTheBestTrialObservedBesideTheRecommendation) {
  const nlohmann::json summary = json_of(dir_ / "run" / "summary.json");
  ASSERT_THAT(summary["stop_reason"].get<std::string>(), HasSubstr("maximum of 4 trials"));
  bool any_success = false;
  double best_cost = 1e300;
  for (const std::string& line : lines_of(dir_ / "run" / "trials.jsonl")) {
    const nlohmann::json t = nlohmann::json::parse(line);
    if (t["success"].get<bool>()) {
      any_success = true;
      best_cost = std::min(best_cost, t["cost"]["objective"].get<double>());
    }
  }
  ASSERT_TRUE(any_success);
  EXPECT_TRUE(summary["optimized"]["success"].get<bool>());
  EXPECT_EQ(summary["optimized"]["cost"].get<double>(), best_cost);
  // The case of the issue: the run's last trial is worse than an earlier success, so "the last
  // trial" and "the best observed" are different answers.
  const nlohmann::json last = nlohmann::json::parse(lines_of(dir_ / "run" / "trials.jsonl").back());
  ASSERT_TRUE(!last["success"].get<bool>() || last["cost"]["objective"].get<double>() > best_cost)
      << "the scenario no longer ends on a worse trial; pick another --max-trials";
  EXPECT_LT(summary["optimized"]["trial"].get<int>(), last["trial"].get<int>());
  // The optimiser's own recommendation is kept beside the result, as the trial it is.
  ASSERT_TRUE(summary.contains("recommended"));
  ASSERT_TRUE(summary["recommended"].is_object());
  const int recommended = summary["recommended"]["trial"].get<int>();
  const nlohmann::json record = nlohmann::json::parse(lines_of(dir_ / "run" / "trials.jsonl").at(static_cast<std::size_t>(recommended)));
  EXPECT_EQ(summary["recommended"]["success"], record["success"]);
  EXPECT_EQ(summary["recommended"]["cost"], record["cost"]["objective"]);
  EXPECT_THAT(stdout_, HasSubstr("best observed succeeded"));
  if (recommended != summary["optimized"]["trial"].get<int>()) {
    EXPECT_THAT(stdout_, HasSubstr("optimiser's recommendation"));
  }
}

// Issue 18 item 10: resuming a finished run says so and keeps its summary (and wall_s) as they were.
TEST_F(FinishedRun, ResumingItKeepsItsFiguresAndSaysSo) {
  const fs::path out = dir_ / "finished_copy";
  copy_run(dir_ / "run", out);
  const std::string before = read_file(out / "summary.json");
  const Finished again = resume(out);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("finished already"));
  EXPECT_EQ(read_file(out / "summary.json"), before);
}

// Issue 18 item 9: records edited by hand are refused on --resume.
TEST_F(FinishedRun, ResumeRefusesEditedRecords) {
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> edits{
      {"negative cost", [](nlohmann::json& j) { j["cost"]["objective"] = -1000.0; }},
      {"success on a failed trial", [](nlohmann::json& j) { j["success"] = true; }},
      {"trial 1e300", [](nlohmann::json& j) { j["trial"] = 1e300; }},
  };
  for (const auto& [what, edit] : edits) {
    const fs::path out = edited_copy("edited_" + std::to_string(&what - &edits.front().first), 0, edit);
    fs::remove(out / "summary.json");
    const Finished again = resume(out);
    EXPECT_EQ(again.exit_code, 2) << what << ": " << again.err;
    EXPECT_THAT(again.err, HasSubstr("trials.jsonl")) << what;
    EXPECT_THAT(again.err, ::testing::Not(HasSubstr("internal error"))) << what;
  }
}

TEST_F(FinishedRun, ResumeRefusesAScenarioEditedSinceTheRunStarted) {
  const fs::path out = dir_ / "scenario_edited";
  copy_run(dir_ / "run", out);
  fs::remove(out / "summary.json");
  const std::string original = read_file(scenario_);
  std::ofstream(scenario_, std::ios::app) << "# edited\n";
  const Finished again = resume(out);
  std::ofstream(scenario_, std::ios::trunc) << original;
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_THAT(again.err, HasSubstr("scenario file"));
  EXPECT_THAT(again.err, HasSubstr("has changed since the run started"));
}

// Issue 18 item 9: taking the hashes out of run.json does not switch the check off.
TEST_F(FinishedRun, ResumeRefusesARunJsonWithoutItsInputHashes) {
  const fs::path out = dir_ / "no_inputs";
  copy_run(dir_ / "run", out);
  fs::remove(out / "summary.json");
  nlohmann::json started = json_of(out / "run.json");
  ASSERT_TRUE(started.contains("inputs"));
  started.erase("inputs");
  std::ofstream(out / "run.json", std::ios::trunc) << started.dump();
  const Finished again = resume(out);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_THAT(again.err, HasSubstr("no field 'inputs'"));
  EXPECT_THAT(again.err, HasSubstr("--overwrite"));
}

// Issue 18 item 8: a link in the folder is not followed; its target is left as it was.
TEST_F(FinishedRun, ALinkInTheFolderIsNeverFollowed) {
  const fs::path out = dir_ / "with_link";
  copy_run(dir_ / "run", out);
  fs::remove(out / "summary.json");
  fs::rename(out / "trials.jsonl", dir_ / "victim.jsonl");
  fs::create_symlink(dir_ / "victim.jsonl", out / "trials.jsonl");
  const std::string victim = read_file(dir_ / "victim.jsonl");
  const Finished again = resume(out);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_THAT(again.err, HasSubstr("symbolic link"));
  EXPECT_EQ(read_file(dir_ / "victim.jsonl"), victim);
}

// Issue 18 item 7: --resume rewrites the CSV logs of a trial that are missing or cut short.
TEST_F(FinishedRun, ResumeRewritesMissingAndShortCsvLogs) {
  const fs::path out = dir_ / "short_logs";
  copy_run(dir_ / "run", out);
  fs::remove(out / "summary.json");
  const std::string series = read_file(out / "trial_0001.csv"), qpos = read_file(out / "trial_0002_qpos.csv");
  fs::remove(out / "trial_0001.csv");
  fs::resize_file(out / "trial_0002_qpos.csv", qpos.size() / 2);
  const Finished again = resume(out);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("CSV logs of trial 1 were missing or short"));
  EXPECT_EQ(read_file(out / "trial_0001.csv"), series);
  EXPECT_EQ(read_file(out / "trial_0002_qpos.csv"), qpos);
}

// Issue 13 item 6a: a scenario without report.camera gets the view that frames the robot; the
// report (optimize's and `wbtune report`'s) is written with its snapshots, not refused for a
// missing camera.lookat. What the default view shows is tested in tests/report/snapshot_test.cpp.
TEST(DefaultCamera, AScenarioWithoutACameraGetsAReportWithItsSnapshots) {
  const fs::path dir = fresh_dir("safety_no_camera"), out = dir / "out";
  const std::string scenario = scenario_copy(dir, "obstacle_avoidance.yaml",
                                             "  camera: {lookat: [0.15, -0.1, 0.62], distance: 1.6, azimuth: 215, elevation: -12}\n", "");
  ASSERT_EQ(read_file(scenario).find("camera"), std::string::npos) << "test bug: the copy still has a camera";
  const Finished run = run_wbtune({"optimize", scenario, "--out", out.string(), "--max-trials", "1", "--no-movie"}, dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, ::testing::Not(HasSubstr("report could not be written")));
  EXPECT_EQ(json_of(out / "summary.json")["camera"], nlohmann::json::object());
  const auto check_snapshots = [&](const std::string& when) {
    EXPECT_TRUE(fs::exists(out / "report.html")) << when;
    for (const char* file : {"snapshots_nominal.png", "snapshots_optimized.png"}) {
      const std::string png = fs::exists(out / file) ? read_file(out / file) : "";
      EXPECT_EQ(png.substr(0, 4), "\x89PNG") << when << ": " << file;
      EXPECT_GT(png.size(), 20000u) << when << ": " << file << " (four rendered 3-D views are not a few kB)";
    }
  };
  check_snapshots("optimize");
  fs::remove(out / "snapshots_nominal.png");
  fs::remove(out / "snapshots_optimized.png");
  const Finished report = run_wbtune({"report", out.string()}, dir);
  EXPECT_EQ(report.exit_code, 0) << report.err;
  check_snapshots("wbtune report");
}

// Issue 18 item 14: SIGTERM and SIGHUP stop the run like SIGINT: the trial under way (or the
// optimiser's step) ends at once and is not logged, the summary is written, and the exit
// status is 130.
class StopSignal : public ::testing::TestWithParam<int> {};

TEST_P(StopSignal, StopsAtOnceWritesTheSummaryAndExits130) {
  const int sig = GetParam();
  const fs::path dir = fresh_dir("safety_signal_" + std::to_string(sig)), out = dir / "out";
  WbtuneProcess run({"optimize", kSource + "/scenarios/obstacle_avoidance.yaml", "--out", out.string(), "--no-report"}, dir);
  const auto give_up = Clock::now() + std::chrono::minutes(2);
  while (Clock::now() < give_up && run.running() && lines_of(out / "trials.jsonl").size() < 1)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  run.send(sig);
  const Finished stopped = run.wait();
  ASSERT_TRUE(stopped.exited) << "killed by signal " << stopped.signal;
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  const nlohmann::json summary = json_of(out / "summary.json");
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_THAT(summary["stop_reason"].get<std::string>(), HasSubstr("--resume"));
}

INSTANTIATE_TEST_SUITE_P(TermAndHup, StopSignal, ::testing::Values(SIGTERM, SIGHUP),
                         [](const ::testing::TestParamInfo<int>& info) { return info.param == SIGTERM ? "SIGTERM" : "SIGHUP"; });

}  // namespace
}  // namespace wbtune::cli::testing
