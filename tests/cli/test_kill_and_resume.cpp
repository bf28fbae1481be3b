// The real executable killed with SIGKILL in the middle of a trial, or stopped with SIGINT,
// then resumed with --resume: it ends with the same trials.jsonl (apart from wall-clock
// fields) and the same result as a run that was never interrupted.
#include "../common/trial_log.hpp"
#include "wbtune_process.hpp"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>

namespace wbtune::cli::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Args = std::vector<std::string>;

const std::string kObstacle = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml";

// Polls until `done` holds; false after two minutes (or when the process ended first).
template <class Done>
bool wait_for(const WbtuneProcess& process, Done&& done) {
  const auto give_up = Clock::now() + std::chrono::minutes(2);
  while (Clock::now() < give_up) {
    if (done()) return true;
    if (!process.running()) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(read_file(out / "summary.json")); }

Args optimize_args(const fs::path& out) { return {"optimize", kObstacle, "--out", out.string(), "--no-report"}; }
Args resume_args(const fs::path& out) {
  Args args = optimize_args(out);
  args.push_back("--resume");
  return args;
}

// The run that is never interrupted (paper preset, seed 1: 6 trials), in `name` (each test
// has its own: ctest runs them in parallel processes).
fs::path uninterrupted(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  const Finished run = run_wbtune(optimize_args(dir / "out"), dir);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return dir / "out";
}

void expect_same_run(const fs::path& out, const fs::path& full) {
  const auto expected = complete_lines(full / "trials.jsonl");
  const auto actual = complete_lines(out / "trials.jsonl");
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_EQ(without_clock(actual[i]), without_clock(expected[i])) << "trial " << i;
  const nlohmann::json a = summary_of(out), b = summary_of(full);
  for (const char* key : {"nominal", "optimized", "trials", "trials_to_success", "confidence", "converged", "stop_reason"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_FALSE(a["interrupted"].get<bool>());
}

// Starts a run (fresh or resumed) and waits until trial `trial` is under way: the log holds
// the trials before it and the trial's own series CSV has grown past a few control steps.
// Trials 1 and 4 of this run simulate 10 s each (their hand never reaches the goal).
void wait_inside_trial(const WbtuneProcess& process, const fs::path& out, int trial) {
  char csv[32];
  std::snprintf(csv, sizeof csv, "trial_%04d.csv", trial);
  const bool inside = wait_for(process, [&] {
    return complete_lines(out / "trials.jsonl").size() == static_cast<std::size_t>(trial) && size_of(out / csv) > 20000;
  });
  ASSERT_TRUE(inside) << "never caught trial " << trial << " under way";
}

TEST(KillAndResume, SigkillInTheMiddleOfATrialTwiceThenResumeGivesTheSameRun) {
  const fs::path full = uninterrupted("sigkill_uninterrupted");
  const fs::path dir = fresh_dir("sigkill"), out = dir / "out";
  {
    WbtuneProcess run(optimize_args(out), dir);
    wait_inside_trial(run, out, 1);
    run.send(SIGKILL);
    const Finished killed = run.wait();
    EXPECT_FALSE(killed.exited);
    EXPECT_EQ(killed.signal, SIGKILL);
  }
  // Killed inside trial 1: the nominal trial is on disk, trial 1 only partly (its CSV is shorter
  // than the finished one's), and there is no summary.
  EXPECT_EQ(complete_lines(out / "trials.jsonl").size(), 1u);
  EXPECT_LT(size_of(out / "trial_0001.csv"), size_of(full / "trial_0001.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  {
    WbtuneProcess run(resume_args(out), dir);
    wait_inside_trial(run, out, 4);
    run.send(SIGKILL);
    EXPECT_EQ(run.wait().signal, SIGKILL);
  }
  EXPECT_EQ(complete_lines(out / "trials.jsonl").size(), 4u);
  const Finished resumed = run_wbtune(resume_args(out), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_run(out, full);
  EXPECT_EQ(summary_of(out)["resumed_trials"].get<int>(), 4);
}

// Ctrl-C is honoured within one control period: the 10 s trial 1 under way ends where it is and
// leaves nothing (not logged, its partial CSV logs removed), the summary says how to go on, and
// --resume runs trial 1 again from the start, ending with the uninterrupted run's trials.
TEST(KillAndResume, SigintAbandonsTheTrialUnderWayThenResumeGivesTheSameRun) {
  const fs::path full = uninterrupted("sigint_uninterrupted");
  const fs::path dir = fresh_dir("sigint"), out = dir / "out";
  WbtuneProcess run(optimize_args(out), dir);
  wait_inside_trial(run, out, 1);
  run.send(SIGINT);
  const Finished stopped = run.wait();
  ASSERT_TRUE(stopped.exited) << "signal " << stopped.signal;
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;  // an interrupted run says so to scripts
  EXPECT_EQ(complete_lines(out / "trials.jsonl").size(), 1u);
  EXPECT_FALSE(fs::exists(out / "trial_0001.csv"));
  EXPECT_FALSE(fs::exists(out / "trial_0001_qpos.csv"));
  const nlohmann::json summary = summary_of(out);
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_THAT(summary["stop_reason"].get<std::string>(), ::testing::HasSubstr("during trial 1"));
  EXPECT_THAT(summary["stop_reason"].get<std::string>(), ::testing::HasSubstr("--resume"));
  const Finished resumed = run_wbtune(resume_args(out), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_run(out, full);
  EXPECT_EQ(summary_of(out)["resumed_trials"].get<int>(), 1);
}

}  // namespace
}  // namespace wbtune::cli::testing
