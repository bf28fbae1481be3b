// `wbtune optimize --parallel 2` as a user runs it: killed with SIGKILL in the middle of a
// batch (its workers die with it: nothing more is written), or stopped with SIGINT, then
// resumed with --resume: it ends with the same trials.jsonl as a run that was never
// interrupted (apart from wall-clock fields), each trial once, in order, naming its batch.
#include "../common/trial_log.hpp"
#include "wbtune_process.hpp"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <thread>

namespace wbtune::cli::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Args = std::vector<std::string>;

const std::string kObstacle = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml";

Args optimize_args(const fs::path& out) { return {"optimize", kObstacle, "--out", out.string(), "--no-report", "--parallel", "2"}; }
Args resume_args(const fs::path& out) {
  Args args = optimize_args(out);
  args.push_back("--resume");
  return args;
}

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(read_file(out / "summary.json")); }

// The uninterrupted run (paper preset, seed 1). Batch 0 is the nominal trial and trial 1 (both
// 10 s simulated), batch 2 trials 4 (10 s) and 5 (0.6 s).
fs::path uninterrupted(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  const Finished run = run_wbtune(optimize_args(dir / "out"), dir);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return dir / "out";
}

// Waits until at most `logged` trials are in the log and trial `trial`'s CSV log is growing.
void wait_inside_trial(const WbtuneProcess& process, const fs::path& out, std::size_t logged, int trial) {
  char csv[32];
  std::snprintf(csv, sizeof csv, "trial_%04d.csv", trial);
  const auto give_up = Clock::now() + std::chrono::minutes(2);
  while (Clock::now() < give_up && process.running()) {
    if (complete_lines(out / "trials.jsonl").size() <= logged && size_of(out / csv) > 20000) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  FAIL() << "never caught trial " << trial << " under way with " << logged << " trials logged";
}

void expect_same_run(const fs::path& out, const fs::path& full) {
  const auto expected = complete_lines(full / "trials.jsonl");
  const auto actual = complete_lines(out / "trials.jsonl");
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(without_clock(actual[i]), without_clock(expected[i])) << "trial " << i;
    EXPECT_EQ(without_clock(actual[i])["trial"], static_cast<int>(i));
    EXPECT_TRUE(without_clock(actual[i]).contains("batch")) << "trial " << i;
  }
  const nlohmann::json a = summary_of(out), b = summary_of(full);
  for (const char* key : {"nominal", "optimized", "trials", "trials_to_success", "confidence", "stop_reason"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_FALSE(a["interrupted"].get<bool>());
}

// The worker of a killed run is gone: its trial's CSV log stops growing.
void expect_workers_gone(const fs::path& csv) {
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::uintmax_t size = size_of(csv);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(size_of(csv), size) << csv << " is still being written after its run was killed";
}

TEST(ParallelCli, SigkillInTheMiddleOfTwoBatchesThenResumeGivesTheSameRun) {
  const fs::path full = uninterrupted("parallel_sigkill_uninterrupted");
  const nlohmann::json first = without_clock(complete_lines(full / "trials.jsonl").at(1));
  ASSERT_EQ(first["batch"], 0) << "trial 1 runs beside the nominal trial";
  const fs::path dir = fresh_dir("parallel_sigkill"), out = dir / "out";
  {
    // Inside batch 0: trial 1 under way beside the nominal trial, which may have finished (the
    // two are about as long; on a loaded machine either may end first).
    WbtuneProcess run(optimize_args(out), dir);
    wait_inside_trial(run, out, 1, 1);
    run.send(SIGKILL);
    EXPECT_EQ(run.wait().signal, SIGKILL);
  }
  expect_workers_gone(out / "trial_0001.csv");
  const std::vector<std::string> logged = complete_lines(out / "trials.jsonl");
  ASSERT_LE(logged.size(), 1u) << "trial 1 is never logged before the nominal trial";
  if (!logged.empty()) {
    EXPECT_EQ(without_clock(logged[0])["trial"], 0);
  }
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  {
    WbtuneProcess run(resume_args(out), dir);
    wait_inside_trial(run, out, 4, 4);  // batch 2: trial 5 (short) may have finished, trial 4 has not
    run.send(SIGKILL);
    EXPECT_EQ(run.wait().signal, SIGKILL);
  }
  expect_workers_gone(out / "trial_0004.csv");
  EXPECT_EQ(complete_lines(out / "trials.jsonl").size(), 4u) << "trial 5 is not logged before trial 4";
  const Finished resumed = run_wbtune(resume_args(out), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_run(out, full);
  EXPECT_EQ(summary_of(out)["resumed_trials"].get<int>(), 4);
}

// SIGINT inside batch 2, trial 4 under way and trial 5 (much shorter) perhaps finished: trials 4
// and 5 are both dropped (5 is never logged before 4), with their CSV logs.
TEST(ParallelCli, SigintMidBatchKeepsTheFinishedTrialsThenResumeGivesTheSameRun) {
  const fs::path full = uninterrupted("parallel_sigint_uninterrupted");
  const fs::path dir = fresh_dir("parallel_sigint"), out = dir / "out";
  WbtuneProcess run(optimize_args(out), dir);
  wait_inside_trial(run, out, 4, 4);
  run.send(SIGINT);
  const Finished stopped = run.wait();
  ASSERT_TRUE(stopped.exited) << "signal " << stopped.signal;
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  EXPECT_EQ(complete_lines(out / "trials.jsonl").size(), 4u);
  for (const char* file : {"trial_0004.csv", "trial_0004_qpos.csv", "trial_0005.csv", "trial_0005_qpos.csv"})
    EXPECT_FALSE(fs::exists(out / file)) << file;
  const nlohmann::json summary = summary_of(out);
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_THAT(summary["stop_reason"].get<std::string>(), ::testing::HasSubstr("during trial 4"));
  const Finished resumed = run_wbtune(resume_args(out), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_run(out, full);
}

}  // namespace
}  // namespace wbtune::cli::testing
