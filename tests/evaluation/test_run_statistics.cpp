// Statistics of benchmark runs against hand-computed values, with failures censored at the budget.
#include "../common/expect_error.hpp"
#include "wbtune/evaluation/benchmark_statistics.hpp"
#include "wbtune/evaluation/run_statistics.hpp"
#include "wbtune/evaluation/summary_files.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace wbtune::evaluation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A run with the given objectives for trials 0.., succeeding first at `success` (if any).
BenchmarkRun run(int instance, std::vector<double> objectives, std::optional<int> success, int budget = 4) {
  BenchmarkRun r;
  r.instance = instance;
  r.optimizer = "x";
  r.budget = budget;
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    record::TrialRecord t;
    t.trial = static_cast<int>(k);
    t.cost.objective = objectives[k];
    t.success = success && static_cast<int>(k) == *success;
    r.trials.push_back(t);
  }
  r.trials_to_success = success;
  r.wall_s = 10.0 * (instance + 1);
  return r;
}

TEST(RunStatistics, CensoredQuantileInterpolatesAndStaysBeyondTheBudgetOnFailures) {
  EXPECT_DOUBLE_EQ(censored_quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(censored_quantile({4, 1, 2, 3}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(censored_quantile({1, 2, 3, 4, 5}, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(censored_quantile({1, 2, kInf}, 0.5), 2.0);
  EXPECT_TRUE(std::isinf(censored_quantile({1, 2, kInf, kInf}, 0.5)));  // between 2 and "> budget"
  EXPECT_DOUBLE_EQ(censored_quantile({1, 2, kInf, kInf}, 0.25), 1.75);
  expect_error_mentioning([] { censored_quantile({}, 0.5); }, {"no values"});
}

TEST(RunStatistics, SummaryOfFourRuns) {
  // Successes at trials 2 and 1, two failures within the budget of 4.
  const std::vector<BenchmarkRun> runs{run(0, {1.0, 0.8, 0.3}, 2), run(1, {1.0, 0.2}, 1),
                                       run(2, {1.0, 0.9, 0.7, 0.6, 0.5}, std::nullopt),
                                       run(3, {1.0, 1.2, 1.1, 0.95, 0.99}, std::nullopt)};
  const OptimizerStatistics s = summarise_runs("x", runs, 4, 11);
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.successes, 2);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.5);
  EXPECT_FALSE(s.median_trials_to_success.has_value());  // between 2 and "> 4"
  ASSERT_TRUE(s.q25_trials_to_success.has_value());
  EXPECT_DOUBLE_EQ(*s.q25_trials_to_success, 1.75);
  EXPECT_FALSE(s.q75_trials_to_success.has_value());
  EXPECT_DOUBLE_EQ(*s.median_trials_among_successes, 1.5);
  EXPECT_EQ(s.success_rate_after, (std::vector<double>{0.0, 0.25, 0.5, 0.5, 0.5}));
  // Best after k: run0 1, .8, .3, .3, .3; run1 1, .2, .2 ...; run2 1, .9, .7, .6, .5; run3 1, 1, 1, .95, .95.
  ASSERT_EQ(s.median_best_cost_after.size(), 5u);
  EXPECT_DOUBLE_EQ(s.median_best_cost_after[0], 1.0);
  EXPECT_DOUBLE_EQ(s.median_best_cost_after[1], 0.85);
  EXPECT_DOUBLE_EQ(s.median_best_cost_after[4], 0.4);
  EXPECT_DOUBLE_EQ(s.wall_s_total, 100.0);
  EXPECT_DOUBLE_EQ(s.wall_s_median, 25.0);
  EXPECT_DOUBLE_EQ(s.trials_total, 2 + 1 + 4 + 4);
  // aRT = (2 + 1 + 4 + 4) / 2 successes; its bootstrap interval holds it, the median's upper bound is beyond the budget.
  EXPECT_DOUBLE_EQ(*s.average_running_time, 5.5);
  ASSERT_TRUE(s.average_running_time_interval.low.has_value());
  EXPECT_LE(*s.average_running_time_interval.low, 5.5);
  EXPECT_FALSE(s.average_running_time_interval.high.has_value());  // some resamples have no success
  EXPECT_FALSE(s.median_trials_to_success_interval.high.has_value());
  EXPECT_EQ(s.bootstrap_resamples, kBootstrapResamples);
  EXPECT_EQ(s.bootstrap_seed, 11u);
  ASSERT_TRUE(s.success_rate_interval.low && s.success_rate_interval.high);
  EXPECT_LT(*s.success_rate_interval.low, 0.5);
  EXPECT_GT(*s.success_rate_interval.high, 0.5);
}

TEST(RunStatistics, FailedTrialsAreSummedOverTheRuns) {
  // Run 0 falls at trial 1, succeeds at 2 and has a controller error at 3 (its batch went on); run 1
  // fails its QP at 1 and 3, falls at 2, never succeeds.
  std::vector<BenchmarkRun> runs{run(0, {1.0, 10.0, 0.3, 10.0}, 2), run(1, {1.0, 10.0, 10.0, 10.0, 0.9}, std::nullopt)};
  runs[0].trials[3].failure = "controller_failure: controller: the QP solver threw";
  runs[0].trials[1].fell = true;
  runs[0].trials[1].failure = "fallen: the torso is below 0.4 m";
  runs[1].trials[1].failure = "qp_failure: the controller could not solve its full QP at 3 of 100 control steps";
  runs[1].trials[2].fell = true;
  runs[1].trials[2].failure = "fallen";
  runs[1].trials[3].failure = "qp_failure: again";
  runs[1].trials[0].failure = "non_finite_state";  // the nominal trial is not the optimiser's
  const OptimizerStatistics s = summarise_runs("x", runs, 4, 11);
  EXPECT_EQ(s.failed_before_first_success, (FailedTrials{2, 2, 0}));
  EXPECT_EQ(s.failed_over_run, (FailedTrials{2, 2, 1}));
  const nlohmann::json j = to_json(s).at("failed_trials");
  EXPECT_DOUBLE_EQ(j.at("before_first_success").at("qp_failures").at("mean_per_run").get<double>(), 1.0);
  EXPECT_EQ(j.at("over_run").at("falls").at("total").get<int>(), 2);
  EXPECT_DOUBLE_EQ(j.at("over_run").at("other_failures").at("mean_per_run").get<double>(), 0.5);
}

TEST(RunStatistics, ErrorsAreCountedAndLeftOut) {
  BenchmarkRun broken = run(5, {}, std::nullopt);
  broken.error = "worker killed";
  const OptimizerStatistics s = summarise_runs("x", {run(0, {1.0, 0.5}, 1), broken}, 4, 11);
  EXPECT_EQ(s.runs, 1);
  EXPECT_EQ(s.errors, 1);
  EXPECT_DOUBLE_EQ(s.success_rate, 1.0);
  EXPECT_DOUBLE_EQ(*s.median_trials_to_success, 1.0);
  const nlohmann::json j = to_json(s);
  for (const char* key : {"success_rate", "median_trials_to_success", "q25_trials_to_success", "q75_trials_to_success",
                          "success_rate_after_trials", "median_best_cost_after_trials", "wall_s_total", "errors"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(RunStatistics, WithoutRunsThereIsNoRate) {
  // Every instance dropped: nothing to report, and nothing that reads like a 0 % result.
  const OptimizerStatistics s = summarise_runs("x", {}, 4, 11);
  EXPECT_EQ(s.runs, 0);
  const nlohmann::json j = to_json(s);
  EXPECT_TRUE(j["success_rate"].is_null());
  EXPECT_TRUE(j["median_trials_to_success"].is_null());
  EXPECT_TRUE(j["median_best_cost_after_trials"].empty());
  EXPECT_TRUE(j["average_running_time"].is_null());
  EXPECT_TRUE(j["success_rate_interval_95"]["low"].is_null());
  EXPECT_TRUE(j["failed_trials"]["over_run"]["falls"]["mean_per_run"].is_null());
}

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(RunStatistics, SummaryFilesHaveAFieldForEveryColumn) {
  // An optimiser with runs (one failure: infinite bounds), one without: every CSV row as wide
  // as the header, every Markdown table row as wide as its header.
  const std::vector<OptimizerStatistics> stats{
      summarise_runs("a", {run(0, {1.0, 0.5}, 1), run(1, {1.0, 0.9, 0.8, 0.7, 0.6}, std::nullopt)}, 4, 3),
      summarise_runs("b", {}, 4, 3)};
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("wbtune-summary-files-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  write_summary_csv(dir / "summary.csv", stats);
  write_summary_markdown(dir / "summary.md", {"obstacle", 2, 0, 4, ""}, stats);
  const auto commas = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
  const std::vector<std::string> csv = lines_of(dir / "summary.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(commas(csv[0]), 30);
  EXPECT_EQ(commas(csv[1]), 30) << csv[1];
  EXPECT_EQ(commas(csv[2]), 30) << csv[2];
  // a: aRT (1 + 4) / 1 = 5, its upper bound and the median's beyond the budget (empty).
  EXPECT_NE(csv[1].find(",5,"), std::string::npos) << csv[1];
  std::size_t tables = 0, pipes = 0;
  for (const std::string& l : lines_of(dir / "summary.md")) {
    if (l.rfind("| optimiser", 0) == 0) {
      ++tables;
      pipes = static_cast<std::size_t>(std::count(l.begin(), l.end(), '|'));
    } else if (l.rfind("|", 0) == 0) {
      EXPECT_EQ(static_cast<std::size_t>(std::count(l.begin(), l.end(), '|')), pipes) << l;
    }
  }
  EXPECT_EQ(tables, 2u);
  std::filesystem::remove_all(dir);
}

TEST(RunStatistics, RunJsonRoundTrips) {
  BenchmarkRun r = run(3, {1.0, 0.4, 0.1}, 2);
  r.trials[1].omega = {0.1, 1.2};
  r.trials[1].failure = "fell";
  r.end_reason = "first success";
  r.seed = 9;
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(to_json(record::benchmark_run_from_json(j, "runs.jsonl line 1")), j);
}

TEST(RunStatistics, TheSuccessRateBandIsTheBootstrapOfTheRuns) {
  // The runs of SummaryOfFourRuns: successes at 2 and 1, two without one, budget 4.
  const std::vector<BenchmarkRun> runs{run(0, {1.0, 0.8, 0.3}, 2), run(1, {1.0, 0.2}, 1),
                                       run(2, {1.0, 0.9, 0.7, 0.6, 0.5}, std::nullopt),
                                       run(3, {1.0, 1.2, 1.1, 0.95, 0.99}, std::nullopt)};
  const OptimizerStatistics s = summarise_runs("x", runs, 4, 11, 500);
  const std::vector<Interval> band = bootstrap_success_rate_band({2, 1, kInf, kInf}, 4, 500, 11);
  ASSERT_EQ(s.success_rate_after_low.size(), 5u);
  ASSERT_EQ(s.success_rate_after_high.size(), 5u);
  for (std::size_t k = 0; k < band.size(); ++k) {
    EXPECT_EQ(s.success_rate_after_low[k], band[k].low) << k;
    EXPECT_EQ(s.success_rate_after_high[k], band[k].high) << k;
    EXPECT_LE(s.success_rate_after_low[k], s.success_rate_after[k]) << k;
    EXPECT_GE(s.success_rate_after_high[k], s.success_rate_after[k]) << k;
  }
  const nlohmann::json j = to_json(s).at("success_rate_after_trials_interval_95");
  EXPECT_EQ(j.at("low").get<std::vector<double>>(), s.success_rate_after_low);
  EXPECT_EQ(j.at("high").get<std::vector<double>>(), s.success_rate_after_high);
  // Without runs there is no band.
  const OptimizerStatistics none = summarise_runs("x", {}, 4, 11);
  EXPECT_TRUE(none.success_rate_after_low.empty() && none.success_rate_after_high.empty());
}

}  // namespace
}  // namespace wbtune::evaluation
