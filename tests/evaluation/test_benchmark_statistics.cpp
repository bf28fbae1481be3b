// The benchmark's statistics (aRT, Wilson and bootstrap intervals, failed trials) against
// hand-computed values, on plain vectors and hand-made trial records.
#include "../common/expect_error.hpp"
#include "wbtune/evaluation/benchmark_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace wbtune::evaluation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(BenchmarkStatistics, AverageRunningTimeCountsFailedRunsAtTheirBudget) {
  // Budget 10: successes at 2 and 5, two runs without one: (2 + 5 + 10 + 10) / 2.
  EXPECT_DOUBLE_EQ(average_running_time({2, kInf, 5, kInf}, 10), 13.5);
  EXPECT_DOUBLE_EQ(average_running_time({3}, 10), 3.0);
  EXPECT_DOUBLE_EQ(average_running_time({1, 2, 3}, 3), 2.0);  // all succeed: the mean
  EXPECT_TRUE(std::isinf(average_running_time({kInf, kInf}, 10)));
  expect_error_mentioning([] { average_running_time({11}, 10); }, {"11", "1..10"});
  expect_error_mentioning([] { average_running_time({0}, 10); }, {"outside 1..10"});
}

TEST(BenchmarkStatistics, WilsonIntervalOfSevenInTen) {
  // (2np + z^2 -+ z sqrt(z^2 + 4np(1-p))) / (2(n + z^2)) with n = 10, p = 0.7, worked out to 20 digits.
  const Interval i = wilson_interval(7, 10);
  EXPECT_NEAR(i.low, 0.39677814746114535211, 1e-12);
  EXPECT_NEAR(i.high, 0.89220873259369896608, 1e-12);
  // 0 of n: the lower bound is 0, the upper z^2 / (n + z^2).
  const Interval none = wilson_interval(0, 5);
  EXPECT_NEAR(none.low, 0.0, 1e-15);
  EXPECT_NEAR(none.high, kZ95 * kZ95 / (5 + kZ95 * kZ95), 1e-12);
  expect_error_mentioning([] { wilson_interval(3, 2); }, {"3 successes of 2 runs"});
  expect_error_mentioning([] { wilson_interval(0, 0); }, {"0 runs"});
}

TEST(BenchmarkStatistics, BootstrapIsReproducibleAndHoldsThePointEstimate) {
  const std::vector<double> runs{2, kInf, 5, kInf, 1, 3, 4, 2, kInf, 6};
  const BootstrapIntervals a = bootstrap_intervals(runs, 10, 2000, 42);
  const BootstrapIntervals b = bootstrap_intervals(runs, 10, 2000, 42);
  EXPECT_EQ(a.average_running_time.low, b.average_running_time.low);
  EXPECT_EQ(a.average_running_time.high, b.average_running_time.high);
  EXPECT_EQ(a.median_trials_to_success.low, b.median_trials_to_success.low);
  EXPECT_EQ(a.median_trials_to_success.high, b.median_trials_to_success.high);
  const double art = average_running_time(runs, 10);  // (2+5+1+3+4+2+6 + 3*10) / 7 = 53 / 7
  EXPECT_DOUBLE_EQ(art, 53.0 / 7.0);
  EXPECT_LT(a.average_running_time.low, art);
  EXPECT_GT(a.average_running_time.high, art);
  EXPECT_TRUE(std::isfinite(a.average_running_time.high));  // 3 failures in 10: a resample without success is rare
  EXPECT_LE(a.median_trials_to_success.low, 3.5);           // the censored median of the runs
  EXPECT_GE(a.median_trials_to_success.high, 3.5);
  // Another seed draws other resamples.
  const BootstrapIntervals c = bootstrap_intervals(runs, 10, 2000, 43);
  EXPECT_TRUE(c.average_running_time.low != a.average_running_time.low ||
              c.average_running_time.high != a.average_running_time.high);
}

TEST(BenchmarkStatistics, BootstrapOfEqualRunsIsThePoint) {
  const BootstrapIntervals b = bootstrap_intervals({4, 4, 4, 4, 4}, 10, 1000, 7);
  EXPECT_EQ(b.average_running_time.low, 4.0);
  EXPECT_EQ(b.average_running_time.high, 4.0);
  EXPECT_EQ(b.median_trials_to_success.low, 4.0);
  EXPECT_EQ(b.median_trials_to_success.high, 4.0);
  // No success at all: every resample's aRT and median are beyond the budget.
  const BootstrapIntervals none = bootstrap_intervals({kInf, kInf, kInf}, 10, 1000, 7);
  EXPECT_TRUE(std::isinf(none.average_running_time.low) && std::isinf(none.average_running_time.high));
  EXPECT_TRUE(std::isinf(none.median_trials_to_success.low));
  expect_error_mentioning([] { bootstrap_intervals({}, 10, 1000, 7); }, {"no runs"});
  expect_error_mentioning([] { bootstrap_intervals({1}, 10, 0, 7); }, {"0 resamples"});
}

TEST(BenchmarkStatistics, BootstrapSeedIsStableAndDependsOnNameAndSeed) {
  EXPECT_EQ(bootstrap_seed(1, "bo"), bootstrap_seed(1, "bo"));
  EXPECT_NE(bootstrap_seed(1, "bo"), bootstrap_seed(2, "bo"));
  EXPECT_NE(bootstrap_seed(1, "bo"), bootstrap_seed(1, "bo-paper"));
}

record::TrialRecord trial(int index, bool fell, std::optional<std::string> failure) {
  record::TrialRecord t;
  t.trial = index;
  t.fell = fell;
  t.failure = std::move(failure);
  return t;
}

TEST(BenchmarkStatistics, FailedTrialsByKindBeforeTheSuccessAndOverTheRun) {
  EXPECT_EQ(trial_failure(trial(1, true, "fallen: torso low")), TrialFailure::Fall);
  EXPECT_EQ(trial_failure(trial(1, false, "qp_failure: the controller could not solve its full QP")), TrialFailure::QpFailure);
  EXPECT_EQ(trial_failure(trial(1, false, "too_short: ended at once; qp_failure: at 1 of 1 steps")), TrialFailure::QpFailure);
  EXPECT_EQ(trial_failure(trial(1, false, "mujoco_warning: bad inertia")), TrialFailure::Other);
  EXPECT_EQ(trial_failure(trial(1, false, std::nullopt)), TrialFailure::None);
  // Nominal trial fell (not counted); 1 fall, 2 QP, 3 none, 4 success, 5 other, 6 fall (a batch after the success).
  const std::vector<record::TrialRecord> trials{trial(0, true, "fallen"),          trial(1, true, "fallen"),
                                                trial(2, false, "qp_failure: x"),  trial(3, false, std::nullopt),
                                                trial(4, false, std::nullopt),     trial(5, false, "non_finite_state"),
                                                trial(6, true, "fallen")};
  const RunFailedTrials with_success = count_failed_trials(trials, 4);
  EXPECT_EQ(with_success.before_first_success, (FailedTrials{1, 1, 0}));
  EXPECT_EQ(with_success.over_run, (FailedTrials{2, 1, 1}));
  const RunFailedTrials without = count_failed_trials(trials, std::nullopt);
  EXPECT_EQ(without.before_first_success, (FailedTrials{2, 1, 1}));
  EXPECT_EQ(without.over_run, (FailedTrials{2, 1, 1}));
  EXPECT_EQ(count_failed_trials(trials, 1).before_first_success, (FailedTrials{}));  // success at once
}

}  // namespace
}  // namespace wbtune::evaluation
