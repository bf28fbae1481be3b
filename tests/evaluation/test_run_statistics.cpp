// Statistics of benchmark runs against hand-computed values, with failures censored at the budget.
#include "../common/expect_error.hpp"
#include "wbtune/evaluation/run_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
  const OptimizerStatistics s = summarise_runs("x", runs, 4);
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
}

TEST(RunStatistics, ErrorsAreCountedAndLeftOut) {
  BenchmarkRun broken = run(5, {}, std::nullopt);
  broken.error = "worker killed";
  const OptimizerStatistics s = summarise_runs("x", {run(0, {1.0, 0.5}, 1), broken}, 4);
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
  const OptimizerStatistics s = summarise_runs("x", {}, 4);
  EXPECT_EQ(s.runs, 0);
  const nlohmann::json j = to_json(s);
  EXPECT_TRUE(j["success_rate"].is_null());
  EXPECT_TRUE(j["median_trials_to_success"].is_null());
  EXPECT_TRUE(j["median_best_cost_after_trials"].empty());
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

}  // namespace
}  // namespace wbtune::evaluation
