// The command route: a trial program given the reference in files and read back from its log.
// With wbtune's own rollout as the program (the real executable's play-trial), optimize gives
// the same omegas and costs as in process; a program that overruns, fails, writes a bad log or
// is stopped gets what command_executor.hpp promises.
#include "execution_test_support.hpp"

#include "wbtune/common/stop_request.hpp"
#include "wbtune/execution/command_executor.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/trial_record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

namespace wbtune::execution {
namespace {

namespace fs = std::filesystem;

const std::string kPlay = std::string(WBTUNE_BINARY) + " play-trial {reference}";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CommandExecutor, ACommandIsCheckedBeforeAnyTrial) {
  EXPECT_NE(error_of([] { CommandExecutor({"  ", 1, 1}); }).find("the command is empty"), std::string::npos);
  const std::string unknown = error_of([] { CommandExecutor({"run {referense} {log}", 1, 1}); });
  EXPECT_NE(unknown.find("unknown placeholder {referense}; the placeholders are {log}, {qpos}, {reference}"), std::string::npos)
      << unknown;
  EXPECT_NE(error_of([] { CommandExecutor({"true", 0.0, 1}); }).find("--trial-timeout 0"), std::string::npos);
  EXPECT_NE(error_of([] { CommandExecutor({"true", 1, 0}); }).find("--trial-attempts 0"), std::string::npos);
}

TEST(CommandExecutor, PlaceholdersAreQuotedForTheShell) {
  EXPECT_EQ(expand_command("prog {log} --x={trial}", {{"log", "/a b/it's.csv"}, {"trial", "3"}}), "prog '/a b/it'\\''s.csv' --x='3'");
}

class CommandRoute : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runner_ = std::make_unique<scenario::TrialRunner>(testing::shipped_runner("obstacle_avoidance.yaml"));
  }
  static void TearDownTestSuite() { runner_.reset(); }
  static std::string stem(const std::string& name) {
    const std::string dir = testing::temp_dir(name);
    fs::create_directories(dir);
    return dir + "/trial_0001";
  }
  static inline std::unique_ptr<scenario::TrialRunner> runner_;
};

TEST_F(CommandRoute, AProgramThatOverrunsItsTimeoutIsKilledAndTheTrialFails) {
  const std::string s = stem("timeout");
  const auto start = std::chrono::steady_clock::now();
  const scenario::TrialOutcome outcome = CommandExecutor({"sleep 30", 0.3, 3}).run(*runner_, runner_->default_omega(), 1, s, {});
  EXPECT_LT(seconds_since(start), 10.0);
  EXPECT_FALSE(outcome.success);
  EXPECT_EQ(outcome.failure.rfind("timeout: the trial program gave no log within 0.3 s", 0), 0u) << outcome.failure;
  EXPECT_EQ(outcome.sums.steps, 0);
  EXPECT_TRUE(fs::exists(s + ".csv"));
  EXPECT_TRUE(fs::exists(s + "_reference.json"));
}

TEST_F(CommandRoute, AFailingProgramIsRunAgainThenTheRunStopsNamingWhy) {
  const std::string s = stem("failing");
  const std::string why =
      error_of([&] { CommandExecutor({"echo the robot is not ready >&2; exit 3", 30, 2}).run(*runner_, runner_->default_omega(), 1, s, {}); });
  EXPECT_NE(why.find("trial 1: the log was refused 2 times"), std::string::npos) << why;
  EXPECT_NE(why.find("exited with status 3"), std::string::npos) << why;
  EXPECT_NE(why.find("the robot is not ready"), std::string::npos) << why;
  EXPECT_NE(testing::read_text(s + "_program.txt").find("attempt 2"), std::string::npos);
}

TEST_F(CommandRoute, ARefusedLogIsKeptAsideAndTheNextAttemptIsTheTrial) {
  const std::string s = stem("retry");
  const std::string command = "if [ -e {log}.first ]; then " + kPlay + "; else touch {log}.first; echo half,a,log > {log}; fi";
  const scenario::TrialOutcome outcome = CommandExecutor({command, 60, 2}).run(*runner_, runner_->default_omega(), 1, s, {});
  const scenario::TrialOutcome in_process = runner_->run(runner_->default_omega());
  EXPECT_EQ(outcome.sums.goal, in_process.sums.goal);
  EXPECT_EQ(outcome.sums.energy, in_process.sums.energy);
  EXPECT_TRUE(fs::exists(s + "_executed.refused-1.csv"));
  EXPECT_TRUE(fs::exists(s + "_qpos.csv"));  // play-trial writes the qpos log too: the report's frames
}

TEST_F(CommandRoute, AStopRequestStopsTheProgram) {
  const std::string s = stem("stop");
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    request_stop();
  });
  const auto start = std::chrono::steady_clock::now();
  bool interrupted = false;
  try {
    CommandExecutor({"sleep 30", 60, 1}).run(*runner_, runner_->default_omega(), 1, s, {});
  } catch (const Interrupted&) {
    interrupted = true;
  }
  stopper.join();
  clear_stop_request();
  EXPECT_TRUE(interrupted);
  EXPECT_LT(seconds_since(start), 10.0);
}

// optimize through the command route and in process: the same trials.
std::vector<record::TrialRecord> optimise(const scenario::TrialRunner& runner, const std::string& dir, const TrialExecutor* executor,
                                          int max_trials, bool resume = false) {
  optim::TaskOptimizationOptions options;
  options.out_dir = dir;
  options.max_trials = max_trials;
  options.executor = executor;
  options.resume = resume;
  optim::optimize_task(runner, options);
  return record::read_trial_log(dir + "/trials.jsonl").records;
}

void expect_same_trials(const std::vector<record::TrialRecord>& route, const std::vector<record::TrialRecord>& in_process) {
  ASSERT_EQ(route.size(), in_process.size());
  for (std::size_t i = 0; i < route.size(); ++i) {
    SCOPED_TRACE("trial " + std::to_string(i));
    ASSERT_EQ(route[i].omega.size(), in_process[i].omega.size());
    for (std::size_t k = 0; k < route[i].omega.size(); ++k) EXPECT_NEAR(route[i].omega[k], in_process[i].omega[k], 1e-9);
    EXPECT_NEAR(route[i].cost.objective, in_process[i].cost.objective, 1e-9);
    EXPECT_EQ(route[i].success, in_process[i].success);
    EXPECT_EQ(route[i].fell, in_process[i].fell);
  }
}

TEST(CommandOptimisation, TheObstacleAndHeavyWeightRunsMatchInProcess) {
  const CommandExecutor play({kPlay, 120, 1});
  for (const char* file : {"obstacle_avoidance.yaml", "heavy_weight.yaml"}) {
    SCOPED_TRACE(file);
    const scenario::TrialRunner runner = testing::shipped_runner(file);
    const auto in_process = optimise(runner, testing::temp_dir(std::string("in_process_") + file), nullptr, 3);
    const auto route = optimise(runner, testing::temp_dir(std::string("command_") + file), &play, 3);
    expect_same_trials(route, in_process);
  }
}

TEST(CommandOptimisation, AProgramWithAnotherControllerIsScoredAndOptimisedToo) {
  // examples/trial-programs/joint_pd_robot: joint PD through inverse kinematics, its own MuJoCo.
  const CommandExecutor pd({std::string(WBTUNE_JOINT_PD_ROBOT) + " {reference} {log} --qpos {qpos}", 120, 1});
  const scenario::TrialRunner runner = testing::shipped_runner("obstacle_avoidance.yaml");
  const std::string dir = testing::temp_dir("command_pd");
  const auto trials = optimise(runner, dir, &pd, 3);
  ASSERT_EQ(trials.size(), 4u);
  EXPECT_FALSE(trials[0].success);  // the obstacle stops its hand too
  EXPECT_FALSE(trials[0].failure.has_value()) << *trials[0].failure;  // no QP: the goal missed, nothing failed
  const std::string in_process_dir = testing::temp_dir("command_pd_in_process");
  const auto in_process = optimise(runner, in_process_dir, nullptr, 3);
  EXPECT_NE(trials[0].cost.j_T, in_process[0].cost.j_T);  // another controller, another execution
  EXPECT_TRUE(std::any_of(trials.begin(), trials.end(), [](const record::TrialRecord& t) { return t.success; }));
  EXPECT_TRUE(fs::exists(dir + "/trial_0000_qpos.csv"));
  EXPECT_EQ(record::read_run_summary(dir + "/summary.json").trials_run_by, "command");
  EXPECT_EQ(record::read_run_summary(in_process_dir + "/summary.json").trials_run_by, "");
}

TEST(CommandOptimisation, ResumeDoesNotRunARobotsTrialAgainForItsLogs) {
  const CommandExecutor play({kPlay, 120, 1});
  const scenario::TrialRunner runner = testing::shipped_runner("obstacle_avoidance.yaml");
  const std::string dir = testing::temp_dir("command_resume");
  optimise(runner, dir, &play, 2);
  fs::remove(dir + "/summary.json");  // as if it had been killed before its end
  fs::remove(dir + "/trial_0001.csv");
  const auto output_written = fs::last_write_time(dir + "/trial_0001_program.txt");
  const auto trials = optimise(runner, dir, &play, 3, true);
  EXPECT_EQ(trials.size(), 4u);
  EXPECT_EQ(fs::last_write_time(dir + "/trial_0001_program.txt"), output_written);
  EXPECT_FALSE(fs::exists(dir + "/trial_0001.csv"));
  EXPECT_TRUE(fs::exists(dir + "/trial_0003_program.txt"));
  // A run whose trials a program ran is not continued with wbtune's own rollouts.
  fs::remove(dir + "/summary.json");
  const std::string why = error_of([&] { optimise(runner, dir, nullptr, 4, true); });
  EXPECT_NE(why.find("the run was started with trials_run_by = \"command\"; this command gives trials_run_by = null"), std::string::npos)
      << why;
}

}  // namespace
}  // namespace wbtune::execution
