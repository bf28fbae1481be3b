#include "wbtune/cost/cost_accumulator.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/common/error.hpp"
#include "../common/expect_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <string>

using wbtune::cost::CostAccumulator;
using wbtune::cost::CostNormaliser;
using wbtune::cost::CostOptions;
using wbtune::cost::CostScalings;
using wbtune::cost::CostSums;
using wbtune::cost::GoalError;
using wbtune::cost::TimeAveraging;

namespace {

constexpr double kPeriod = 0.01;  // 100 Hz control, as the authors ran it
constexpr int kSteps = 100;       // t_k = k * 0.01 s, k = 0..100, t_e = 1 s

double step_time(int k) { return k * kPeriod; }

// A trial where only the tracking error is non-zero: eps(t) = error(t) along x.
CostSums tracking_only_trial(const std::function<double(double)>& error, double goal_time = 1.0) {
  CostAccumulator accumulator(goal_time);
  for (int k = 0; k <= kSteps; ++k) {
    const double t = step_time(k);
    accumulator.add_errors(t, Eigen::Vector3d(error(t), 0, 0), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(2));
  }
  return accumulator.sums();
}

// A trial with constant goal error |eps_goal| = g and constant torque |tau| = tau_norm.
CostSums goal_and_energy_trial(double g, double tau_norm, double goal_time) {
  CostAccumulator accumulator(goal_time);
  for (int k = 0; k <= kSteps; ++k) {
    accumulator.add_step(step_time(k), Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.1, 0.2, 0.3),
                         Eigen::Vector3d(0.1, 0.2, 0.3 + g), Eigen::Vector2d(0.6 * tau_norm, 0.8 * tau_norm));
  }
  return accumulator.sums();
}

}  // namespace

TEST(CostAccumulator, ConstantTrackingError) {
  // |eps| = 0.02 m on 101 steps: sum 101 * 4e-4; paper average sum / 1 s; integral average 4e-4.
  const CostSums sums = tracking_only_trial([](double) { return 0.02; });
  EXPECT_EQ(sums.steps, 101);
  EXPECT_DOUBLE_EQ(sums.duration, 1.0);
  EXPECT_NEAR(sums.tracking, 101 * 4e-4, 1e-15);
  EXPECT_NEAR(sums.tracking_dt, 4e-4, 1e-15);
  EXPECT_EQ(sums.goal, 0.0);
  EXPECT_EQ(sums.energy, 0.0);
}

TEST(CostAccumulator, LinearRampTrackingError) {
  // eps(t) = 2 t: sum_k 4 (k dt)^2 = 4 dt^2 N (N + 1)(2N + 1) / 6 = 4e-4 * 338350 = 135.34.
  const CostSums sums = tracking_only_trial([](double t) { return 2.0 * t; });
  EXPECT_NEAR(sums.tracking, 135.34, 1e-10);
  // Riemann sum of the integral of 4 t^2 over [0, 1] (4/3 in the limit): 135.34 * dt.
  EXPECT_NEAR(sums.tracking_dt, 1.3534, 1e-12);
}

TEST(CostAccumulator, GoalWeightIsTheTenthPowerOfRelativeTime) {
  const CostAccumulator accumulator(2.5);
  EXPECT_EQ(accumulator.goal_weight(0.0), 0.0);
  EXPECT_DOUBLE_EQ(accumulator.goal_weight(2.5), 1.0);
  EXPECT_DOUBLE_EQ(accumulator.goal_weight(1.25), 1.0 / 1024.0);
  EXPECT_DOUBLE_EQ(accumulator.goal_weight(5.0), 1024.0);
}

TEST(CostAccumulator, GoalAndEnergyOfConstantSignals) {
  // Goal error 0.1 m, t_n = 1 s: sum_k (k/100)^10 * 0.01 over k = 0..100; energy |tau|^2 = 9.
  const CostSums sums = goal_and_energy_trial(0.1, 3.0, 1.0);
  double gamma_sum = 0.0, gamma_dt_sum = 0.0;
  for (int k = 0; k <= kSteps; ++k) {
    gamma_sum += std::pow(k / 100.0, 10);
    gamma_dt_sum += std::pow(k / 100.0, 10) * (k > 0 ? kPeriod : 0.0);
  }
  EXPECT_NEAR(sums.goal, 0.01 * gamma_sum, 1e-14);
  EXPECT_NEAR(sums.goal_dt, 0.01 * gamma_dt_sum, 1e-15);
  EXPECT_NEAR(sums.energy, 101 * 9.0, 1e-10);
  EXPECT_NEAR(sums.energy_dt, 9.0, 1e-12);
  EXPECT_NEAR(sums.max_energy, 9.0, 1e-12);
  EXPECT_EQ(sums.tracking, 0.0);
}

TEST(CostAccumulator, ClosestSoFarGoalErrorKeepsTheRunningMinimum) {
  // Goal errors 0.3, 0.1, 0.2, 0.05, 0.4 m at t = 1..5 s, t_n = 2 s. Instantaneous: each squared
  // error weighs gamma(t) = (t/2)^10; closest so far: the running minimum 0.3, 0.1, 0.1, 0.05, 0.05.
  const double errors[] = {0.3, 0.1, 0.2, 0.05, 0.4};
  const double running_min[] = {0.3, 0.1, 0.1, 0.05, 0.05};
  CostAccumulator instantaneous(2.0);
  CostAccumulator closest(2.0, GoalError::ClosestSoFar);
  double expected_instantaneous = 0.0, expected_closest = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double t = k + 1.0;
    const double gamma = std::pow(t / 2.0, 10);
    expected_instantaneous += gamma * errors[k] * errors[k];
    expected_closest += gamma * running_min[k] * running_min[k];
    // The error split over two axes, so the squared norm (not one coordinate) must be tracked.
    const Eigen::Vector2d goal_error(0.6 * errors[k], 0.8 * errors[k]);
    instantaneous.add_errors(t, Eigen::Vector2d::Zero(), goal_error, Eigen::Vector2d(1, 0));
    closest.add_errors(t, Eigen::Vector2d::Zero(), goal_error, Eigen::Vector2d(1, 0));
  }
  EXPECT_NEAR(instantaneous.sums().goal, expected_instantaneous, 1e-12 * expected_instantaneous);
  EXPECT_NEAR(closest.sums().goal, expected_closest, 1e-12 * expected_closest);
  // Both keep the closest approach, whichever goal error they score.
  EXPECT_NEAR(instantaneous.sums().min_goal_error_sq, 0.0025, 1e-15);
  EXPECT_NEAR(closest.sums().min_goal_error_sq, 0.0025, 1e-15);
  // Tracking and energy do not depend on the choice.
  EXPECT_EQ(closest.sums().energy, instantaneous.sums().energy);
}

TEST(CostAccumulator, FirstStepAfterZeroCountsFromTheTrialStart) {
  // Steps at 0.5 s and 1.5 s with |eps| = 1: the first weighs 0.5 s, the second 1 s.
  CostAccumulator accumulator(1.0);
  accumulator.add_errors(0.5, Eigen::Vector2d(1, 0), Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 0));
  accumulator.add_errors(1.5, Eigen::Vector2d(0, 1), Eigen::Vector2d::Zero(), Eigen::Vector2d(2, 0));
  EXPECT_DOUBLE_EQ(accumulator.sums().tracking, 2.0);
  EXPECT_DOUBLE_EQ(accumulator.sums().tracking_dt, 1.5);
  EXPECT_DOUBLE_EQ(accumulator.sums().energy_dt, 0.5 * 1 + 1.0 * 4);
  EXPECT_DOUBLE_EQ(accumulator.sums().max_energy, 4.0);
}

TEST(CostNormaliser, PaperSumAndIntegralAveragesOfConstantError) {
  CostAccumulator with_tracking(1.0);
  for (int k = 0; k <= kSteps; ++k) {
    with_tracking.add_errors(step_time(k), Eigen::Vector2d(0.02, 0), Eigen::Vector2d::Zero(), Eigen::Vector2d(3, 0));
  }
  CostNormaliser paper;
  const auto p = paper.score(with_tracking.sums());
  EXPECT_NEAR(p.tracking, 101 * 4e-4, 1e-14);  // (1/t_e) sum_k, t_e = 1 s
  EXPECT_NEAR(p.energy, 101.0, 1e-12);         // each step 9 / E_1 = 1
  EXPECT_NEAR(p.total, 101 * 4e-4 + 101.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.normalised, 1.0);
  CostNormaliser integral({.weights = {}, .averaging = TimeAveraging::Integral});
  const auto i = integral.score(with_tracking.sums());
  EXPECT_NEAR(i.tracking, 4e-4, 1e-16);
  EXPECT_NEAR(i.energy, 1.0, 1e-14);
  EXPECT_NEAR(i.total, 1.0004, 1e-14);
}

TEST(CostNormaliser, EnergyAndTotalScalingsComeFromTheFirstTrialOnly) {
  CostNormaliser normaliser;
  // Trial 1: goal error 0.1 m with t_n = 1 s, |tau| = 3 (E_1 = 9).
  const CostSums first_sums = goal_and_energy_trial(0.1, 3.0, 1.0);
  const auto first = normaliser.score(first_sums);
  const double first_total = first_sums.goal / 1.0 + 101.0;  // energy: 101 * 9 / 9 / 1 s
  EXPECT_NEAR(first.total, first_total, 1e-12);
  EXPECT_DOUBLE_EQ(first.normalised, 1.0);
  EXPECT_DOUBLE_EQ(first.scalings.first_trial_max_energy, 9.0);
  EXPECT_DOUBLE_EQ(first.max_energy, 1.0);

  // Trial 2: twice the torque (E = 36 > E_1) and no goal error; scaled by E_1 = 9, not 36.
  const auto second = normaliser.score(goal_and_energy_trial(0.0, 6.0, 1.0));
  EXPECT_NEAR(second.energy, 101 * 36.0 / 9.0, 1e-10);
  EXPECT_NEAR(second.max_energy, 4.0, 1e-12);
  EXPECT_NEAR(second.total, 404.0, 1e-10);
  EXPECT_NEAR(second.normalised, 404.0 / first_total, 1e-12);
  EXPECT_DOUBLE_EQ(second.scalings.first_trial_total, first.total);

  // Trial 3 with less torque: still E_1 and J_1 from trial 1.
  const auto third = normaliser.score(goal_and_energy_trial(0.0, 1.5, 1.0));
  EXPECT_NEAR(third.energy, 101 * 2.25 / 9.0, 1e-12);
  EXPECT_NEAR(third.normalised, 101 * 0.25 / first_total, 1e-12);
}

TEST(CostNormaliser, WeightsScaleTheComponentsOfTheTotal) {
  CostNormaliser normaliser({.weights = {.tracking = 2.0, .goal = 0.5, .energy = 0.0}});
  CostAccumulator accumulator(1.0);
  for (int k = 0; k <= kSteps; ++k) {
    accumulator.add_errors(step_time(k), Eigen::Vector2d(0.1, 0), Eigen::Vector2d(0.2, 0), Eigen::Vector2d(5, 0));
  }
  const auto cost = normaliser.score(accumulator.sums());
  double gamma_sum = 0.0;
  for (int k = 0; k <= kSteps; ++k) gamma_sum += std::pow(k / 100.0, 10);
  EXPECT_NEAR(cost.tracking, 101 * 0.01, 1e-13);
  EXPECT_NEAR(cost.goal, 0.04 * gamma_sum, 1e-13);
  EXPECT_NEAR(cost.energy, 101.0, 1e-12);  // reported, weight 0 keeps it out of the total
  EXPECT_NEAR(cost.total, 2.0 * 101 * 0.01 + 0.5 * 0.04 * gamma_sum, 1e-12);
}

TEST(CostNormaliser, RestoredScalingsScoreLikeTheOriginalRun) {
  CostNormaliser original;
  original.score(goal_and_energy_trial(0.1, 3.0, 1.0));
  const auto later = goal_and_energy_trial(0.05, 4.0, 1.0);
  const auto expected = original.score(later);
  const CostScalings saved = original.scalings();

  CostNormaliser resumed;
  EXPECT_FALSE(resumed.has_scalings());
  resumed.restore(saved);
  const auto again = resumed.score(later);
  EXPECT_EQ(again.total, expected.total);
  EXPECT_EQ(again.normalised, expected.normalised);
  EXPECT_EQ(again.scalings.first_trial_max_energy, 9.0);
}

TEST(CostBadInput, MismatchedTaskVectorSizes) {
  CostAccumulator accumulator(1.0);
  expect_error_mentioning(
      [&] { accumulator.add_step(0.0, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero()); },
      {"sizes 3, 2 and 3", "t = 0 s"});
}

TEST(CostBadInput, NaNTorque) {
  CostAccumulator accumulator(1.0);
  expect_error_mentioning(
      [&] { accumulator.add_errors(0.3, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector3d(0, 1, std::nan(""))); },
      {"tau entry 2 is nan", "t = 0.3 s"});
}

TEST(CostBadInput, InfiniteActualPosition) {
  CostAccumulator accumulator(1.0);
  expect_error_mentioning(
      [&] { accumulator.add_step(0.1, Eigen::Vector2d::Zero(), Eigen::Vector2d(INFINITY, 0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()); },
      {"actual entry 0 is inf"});
}

TEST(CostBadInput, NonIncreasingStepTimes) {
  CostAccumulator accumulator(1.0);
  accumulator.add_errors(0.2, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  expect_error_mentioning(
      [&] { accumulator.add_errors(0.2, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()); },
      {"step time 0.2 s is not after the previous step at 0.2 s"});
  EXPECT_EQ(accumulator.sums().steps, 1);
}

TEST(CostBadInput, NegativeStepTime) {
  CostAccumulator accumulator(1.0);
  expect_error_mentioning(
      [&] { accumulator.add_errors(-0.01, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()); },
      {"step time -0.01 s", ">= 0"});
}

TEST(CostBadInput, NonPositiveGoalTime) {
  expect_error_mentioning([] { CostAccumulator accumulator(0.0); }, {"goal time t_n", "is 0 s"});
}

TEST(CostBadInput, TrialWithoutDuration) {
  CostNormaliser normaliser;
  expect_error_mentioning([&] { normaliser.score(CostAccumulator(1.0).sums()); }, {"0 steps"});
  EXPECT_FALSE(normaliser.has_scalings());
}

TEST(CostBadInput, FirstTrialWithoutTorque) {
  CostNormaliser normaliser;
  CostAccumulator accumulator(1.0);
  accumulator.add_errors(0.5, Eigen::Vector2d(1, 0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  expect_error_mentioning([&] { normaliser.score(accumulator.sums()); }, {"maximum instantaneous energy", "is 0"});
  EXPECT_FALSE(normaliser.has_scalings());
}

TEST(CostBadInput, FirstTrialWithZeroTotal) {
  CostNormaliser normaliser({.weights = {.tracking = 1.0, .goal = 1.0, .energy = 0.0}});
  CostAccumulator accumulator(1.0);
  accumulator.add_errors(0.5, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 0));
  expect_error_mentioning([&] { normaliser.score(accumulator.sums()); }, {"first trial's j_T is 0"});
}

TEST(CostBadInput, InvalidRestoredScalings) {
  CostNormaliser normaliser;
  expect_error_mentioning([&] { normaliser.restore({0.0, 1.0}); }, {"maximum energy is 0"});
  expect_error_mentioning([&] { normaliser.restore({1.0, std::nan("")}); }, {"j_T is nan"});
  expect_error_mentioning([&] { (void)normaliser.scalings(); }, {"no scalings yet"});
}

TEST(CostBadInput, NegativeOrAllZeroWeights) {
  expect_error_mentioning([] { CostNormaliser n({.weights = {.tracking = -1.0}}); }, {"tracking weight is -1"});
  expect_error_mentioning([] { CostNormaliser n({.weights = {0.0, 0.0, 0.0}}); }, {"all 0"});
}
