// A run gives the same trials every time; an interrupted or killed run resumed from its
// trials.jsonl ends with the same trials and result as an uninterrupted one.
#include "../common/trial_log.hpp"
#include "scenario_test_support.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace wbtune::scenario {
namespace {

using namespace wbtune::scenario::testing;

std::vector<std::string> log_lines(const std::string& dir) {
  std::ifstream in(dir + "/trials.jsonl");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void expect_same_trials(const std::string& a, const std::string& b) {
  const auto la = log_lines(a), lb = log_lines(b);
  ASSERT_EQ(la.size(), lb.size());
  for (std::size_t i = 0; i < la.size(); ++i) EXPECT_EQ(without_clock(la[i]), without_clock(lb[i])) << "trial " << i;
}

class ResumeTest : public ::testing::Test {
 protected:
  static const TrialRunner& runner() {
    static const TrialRunner r(load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"));
    return r;
  }
  // 6 trials after the nominal one: the Sobol design, then BO with fitted hyperparameters.
  static record::RunSummary optimize(const std::string& dir, bool resume = false, int max_trials = 6) {
    optim::TaskOptimizationOptions options;
    options.out_dir = dir;
    options.resume = resume;
    options.max_trials = max_trials;
    options.preset = "default";  // Sobol design + continuous EI: more state to restore than the paper preset
    return optim::optimize_task(runner(), options);
  }
};

TEST_F(ResumeTest, SameSeedGivesIdenticalTrialLogs) {
  const std::string a = temp_dir("determinism_a"), b = temp_dir("determinism_b");
  optimize(a);
  optimize(b);
  expect_same_trials(a, b);
  EXPECT_GE(log_lines(a).size(), 3u);
}

TEST_F(ResumeTest, KilledRunWithHalfWrittenLineResumesToTheSameResult) {
  const std::string full = temp_dir("resume_full"), killed = temp_dir("resume_killed");
  const record::RunSummary uninterrupted = optimize(full);
  // What SIGKILL during trial 5 leaves: trials 0-3 complete, trial 4 half written.
  optimize(killed);
  auto lines = log_lines(killed);
  ASSERT_GT(lines.size(), 5u);
  {
    std::ofstream out(killed + "/trials.jsonl", std::ios::trunc);
    for (std::size_t i = 0; i < 4; ++i) out << lines[i] << "\n";
    out << lines[4].substr(0, lines[4].size() / 2);
  }
  std::filesystem::remove(killed + "/summary.json");
  const record::RunSummary resumed = optimize(killed, true);
  expect_same_trials(full, killed);
  EXPECT_EQ(resumed.optimisation.value().resumed_trials, 4);
  EXPECT_EQ(record::to_json(resumed)["optimized"], record::to_json(uninterrupted)["optimized"]);
  EXPECT_EQ(resumed.trials_to_success, uninterrupted.trials_to_success);
  EXPECT_EQ(resumed.optimisation.value().stop_reason, uninterrupted.optimisation.value().stop_reason);
}

// A stop requested while the nominal trial runs (here before it starts, as a signal would):
// the trial ends at its first control period and is dropped, nothing has finished, so the run
// throws Interrupted and writes no summary; --resume then starts from the nominal trial and
// ends with the trials of an uninterrupted run.
TEST_F(ResumeTest, StopRequestDuringTheNominalTrialLeavesNothingAndResumeStartsOver) {
  const std::string full = temp_dir("stop_full"), stopped = temp_dir("stop_stopped");
  optimize(full);
  optim::request_stop();  // as the SIGINT handler does
  EXPECT_THROW((void)optimize(stopped), Interrupted);
  EXPECT_EQ(log_lines(stopped).size(), 0u);
  EXPECT_FALSE(std::filesystem::exists(stopped + "/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(stopped + "/trial_0000.csv"));
  optim::testing_clear_stop();  // as a new process starts
  const record::RunSummary resumed = optimize(stopped, true);
  EXPECT_FALSE(resumed.optimisation.value().interrupted);
  expect_same_trials(full, stopped);
}

TEST_F(ResumeTest, ResumeRejectsADifferentRun) {
  const std::string dir = temp_dir("resume_mismatch");
  optimize(dir, false, 2);
  optim::TaskOptimizationOptions options;
  options.out_dir = dir;
  options.resume = true;
  options.max_trials = 2;
  options.preset = "paper";
  try {
    optim::optimize_task(runner(), options);
    FAIL() << "resumed a run made with another preset";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("preset"));
  }
}

TEST_F(ResumeTest, CorruptLineBeforeTheLastIsAnError) {
  const std::string dir = temp_dir("resume_corrupt");
  optimize(dir, false, 3);
  auto lines = log_lines(dir);
  ASSERT_GE(lines.size(), 3u);
  {
    std::ofstream out(dir + "/trials.jsonl", std::ios::trunc);
    out << lines[0] << "\n" << "{not json\n" << lines[2] << "\n";
  }
  try {
    optimize(dir, true, 3);
    FAIL() << "resumed from a corrupt log";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("trials.jsonl:2"));
  }
}

TEST_F(ResumeTest, NothingToResumeIsAnError) {
  EXPECT_THROW(optimize(temp_dir("resume_nothing"), true), Error);
}

}  // namespace
}  // namespace wbtune::scenario
