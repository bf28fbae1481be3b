// The test-function suite (evaluation/test_function_suite.hpp) and its benchmark
// (evaluation/function_benchmark.hpp): every kind has its minimum 0 at the instance's optimum and
// is positive elsewhere, hand-computed values, orthogonal rotations for the rotated kinds only,
// instances that are reproducible and differ from each other, noise of the stated size around
// the noise-free value; the benchmark's normalised score against hand-computed values, its
// independence of the thread count, BO ahead of random search on the sphere, and its errors.
#include "../common/expect_error.hpp"
#include "wbtune/evaluation/function_benchmark.hpp"
#include "wbtune/evaluation/test_function_suite.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wbtune::evaluation {
namespace {

bool rotated(const TestFunction& f) { return !f.rotation.isIdentity(0.0); }

TEST(TestFunctionSuite, EveryKindIsZeroAtItsOptimumAndPositiveAroundIt) {
  ASSERT_GE(test_function_kinds().size(), 10u);
  bo::Random random(3);
  for (const std::string& kind : test_function_kinds())
    for (int d : {2, 5, 12}) {
      SCOPED_TRACE(kind + " d " + std::to_string(d));
      const TestFunction f = make_test_function(kind, d, 1, 7);
      ASSERT_EQ(f.x_opt.size(), d);
      EXPECT_LE(f.x_opt.cwiseAbs().maxCoeff(), 4.0);
      EXPECT_NEAR(f.value(f.x_opt), 0.0, 1e-12);
      for (int k = 0; k < 20; ++k) {
        Eigen::VectorXd x(d);
        for (int i = 0; i < d; ++i) x[i] = random.uniform(-5.0, 5.0);
        EXPECT_GT(f.value(x), 0.0);
      }
    }
}

TEST(TestFunctionSuite, HandComputedValuesOfTheUnrotatedKinds) {
  const TestFunction sphere = make_test_function("sphere", 3, 0, 1);
  ASSERT_FALSE(rotated(sphere));
  EXPECT_NEAR(sphere.value(sphere.x_opt + Eigen::Vector3d(1.0, -2.0, 0.5)), 1.0 + 4.0 + 0.25, 1e-12);
  const TestFunction rastrigin = make_test_function("rastrigin", 2, 0, 1);
  // z = (0.5, 0): 0.25 - 10 cos(pi) + 10 (the other axis is 1 - 1 = 0) = 20.25.
  EXPECT_NEAR(rastrigin.value(rastrigin.x_opt + Eigen::Vector2d(0.5, 0.0)), 20.25, 1e-12);
  const TestFunction ackley = make_test_function("ackley", 2, 0, 1);
  // z = (1, 1) on Ackley's domain, 5 / 32.768 on the box: cos(2 pi) = 1, so -20 exp(-0.2) - e + 20 + e.
  const double unit = 5.0 / 32.768;
  EXPECT_NEAR(ackley.value(ackley.x_opt + Eigen::Vector2d(unit, unit)), 20.0 - 20.0 * std::exp(-0.2), 1e-12);
  const TestFunction step = make_test_function("step_ellipsoid", 2, 0, 1);
  // A plateau: every point with |z_i| < 0.25 has the optimum's value.
  const Eigen::VectorXd near = step.x_opt + step.rotation.transpose() * Eigen::Vector2d(0.2, -0.2);
  EXPECT_DOUBLE_EQ(step.value(near), 0.0);
}

TEST(TestFunctionSuite, RotationsAreOrthogonalAndOnlyForTheRotatedKinds) {
  for (const std::string& kind : test_function_kinds()) {
    const TestFunction f = make_test_function(kind, 6, 2, 5);
    EXPECT_TRUE((f.rotation.transpose() * f.rotation).isIdentity(1e-12)) << kind;
    EXPECT_NEAR(std::abs(f.rotation.determinant()), 1.0, 1e-12) << kind;
  }
  EXPECT_TRUE(rotated(make_test_function("ellipsoid", 6, 2, 5)));
  EXPECT_TRUE(rotated(make_test_function("rastrigin_rotated", 6, 2, 5)));
  EXPECT_FALSE(rotated(make_test_function("rastrigin", 6, 2, 5)));
}

TEST(TestFunctionSuite, InstancesAreReproducibleAndDistinct) {
  const TestFunction a = make_test_function("rosenbrock", 4, 3, 11);
  const TestFunction again = make_test_function("rosenbrock", 4, 3, 11);
  EXPECT_EQ(a.x_opt, again.x_opt);
  EXPECT_EQ(a.rotation, again.rotation);
  EXPECT_NE(a.x_opt, make_test_function("rosenbrock", 4, 4, 11).x_opt);
  EXPECT_NE(a.x_opt, make_test_function("rosenbrock", 4, 3, 12).x_opt);
  EXPECT_NE(a.x_opt, make_test_function("ellipsoid", 4, 3, 11).x_opt);
}

TEST(TestFunctionSuite, NoisyKindsScatterAroundTheNoiseFreeValue) {
  const TestFunction f = make_test_function("noisy_sphere", 3, 0, 1);
  ASSERT_GT(f.noise_sd, 0.0);
  const Eigen::VectorXd x = Eigen::Vector3d(1.0, 1.0, 1.0);
  bo::Random noise(9);
  const int n = 20000;
  double sum = 0.0, squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = f.observe(x, noise) - f.value(x);
    sum += e;
    squares += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 * f.noise_sd / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(squares / n), f.noise_sd, 0.03 * f.noise_sd);
  bo::Random unused(9);
  const TestFunction clean = make_test_function("sphere", 3, 0, 1);
  EXPECT_EQ(clean.observe(x, unused), clean.value(x));
}

TEST(TestFunctionSuite, RefusesAnUnknownKindAndOneDimension) {
  expect_error_mentioning([] { make_test_function("himmelblau", 2, 0, 1); }, {"'himmelblau' is unknown", "sphere"});
  expect_error_mentioning([] { make_test_function("sphere", 1, 0, 1); }, {"dimension 1 is below 2"});
}

FunctionBenchmarkOptions small_suite() {
  FunctionBenchmarkOptions o;
  o.functions = {"sphere"};
  o.dimensions = {2};
  o.instances = 2;
  o.seeds = 2;
  o.optimizers = {"bo", "random"};
  return o;
}

TEST(FunctionBenchmark, ScoresAgainstRandomSearchAndBoAheadOnTheSphere) {
  const FunctionBenchmarkResult r = run_function_benchmark(small_suite());
  ASSERT_EQ(r.runs.size(), 8u);
  ASSERT_EQ(r.cells.size(), 2u);
  EXPECT_EQ(function_benchmark_budget(9), 50);
  EXPECT_EQ(function_benchmark_budget(10), 100);
  // With two seeds random search's median is the mean of its two regrets, so its scores on an
  // instance are 100 (1 - r1 / m) and 100 (1 - r2 / m): they add up to 0.
  for (int instance : {0, 1}) {
    double sum = 0.0;
    for (const FunctionRun& run : r.runs)
      if (run.optimizer == "random" && run.instance == instance) sum += run.score;
    EXPECT_NEAR(sum, 0.0, 1e-9);
  }
  EXPECT_NEAR(r.overall_scores[1].second, 0.0, 1e-9);
  // A score is 100 (1 - regret / random's median on the instance).
  for (const FunctionRun& run : r.runs) {
    std::vector<double> random_regrets;
    for (const FunctionRun& other : r.runs)
      if (other.optimizer == "random" && other.instance == run.instance) random_regrets.push_back(other.regret);
    ASSERT_EQ(random_regrets.size(), 2u);
    EXPECT_NEAR(run.score, 100.0 * (1.0 - run.regret / ((random_regrets[0] + random_regrets[1]) / 2.0)), 1e-9);
  }
  const FunctionCell& bo = r.cells[0];
  const FunctionCell& random = r.cells[1];
  ASSERT_EQ(bo.optimizer, "bo");
  EXPECT_LT(bo.median_regret, random.median_regret);
  EXPECT_LE(bo.median_regret_interval.low, bo.median_regret);
  EXPECT_GE(bo.median_regret_interval.high, bo.median_regret);
  EXPECT_GT(r.overall_scores[0].second, 50.0);
  EXPECT_NE(function_benchmark_markdown(r, {"bo", "random"}).find("| sphere | 2 |"), std::string::npos);
  expect_error_mentioning([&] { function_benchmark_markdown(r, {"bo", "cmaes"}); }, {"'cmaes' has no runs on sphere"});
  expect_error_mentioning([&] { function_benchmark_markdown(r, {}); }, {"no optimisers"});
}

// Regressions on shifted instances, the suite's own cells (3 instances x 5 seeds, seed 1):
//  - sphere 2-D: when the suite handed the optimisers a grid step of a tenth of the box, BO's
//    repeat guard took half of it as "the same trial", and the default preset stalled at a
//    median regret of 0.08 (1.9e-8 without);
//  - Ackley 2-D: with the noise kept below a tenth of the output spread, the ripples had to be
//    interpolated by length scales at their lower bound, and one run of the 15 ended at 12.6,
//    worse than random search's median (11.3); with the noise allowed up to the spread the
//    worst run ends at 0.036.
TEST(FunctionBenchmark, ShiftedInstancesNoStallAndNoSeedWorseThanRandomSearch) {
  FunctionBenchmarkOptions o;
  o.functions = {"sphere", "ackley"};
  o.dimensions = {2};
  o.optimizers = {"bo", "random"};
  o.jobs = 2;
  const FunctionBenchmarkResult r = run_function_benchmark(o);
  ASSERT_EQ(r.cells.size(), 4u);
  const FunctionCell& sphere_bo = r.cells[0];
  const FunctionCell& ackley_bo = r.cells[2];
  const FunctionCell& ackley_random = r.cells[3];
  ASSERT_EQ(sphere_bo.function + "/" + sphere_bo.optimizer, "sphere/bo");
  ASSERT_EQ(ackley_bo.function + "/" + ackley_bo.optimizer, "ackley/bo");
  ASSERT_EQ(ackley_random.function + "/" + ackley_random.optimizer, "ackley/random");
  EXPECT_LT(sphere_bo.median_regret, 1e-5);
  EXPECT_LT(ackley_bo.median_regret, ackley_random.q25_regret);
  EXPECT_LE(ackley_bo.worst_regret, ackley_random.median_regret);
}

TEST(FunctionBenchmark, TheRunsDoNotDependOnTheThreads) {
  FunctionBenchmarkOptions o = small_suite();
  o.functions = {"noisy_ackley"};
  o.optimizers = {"random", "crs2"};
  const FunctionBenchmarkResult one = run_function_benchmark(o);
  o.jobs = 2;
  const FunctionBenchmarkResult two = run_function_benchmark(o);
  EXPECT_EQ(function_benchmark_runs_csv(one), function_benchmark_runs_csv(two));
}

TEST(FunctionBenchmark, RefusesASuiteWithoutRandomSearchAndBadNames) {
  FunctionBenchmarkOptions o = small_suite();
  o.optimizers = {"bo"};
  expect_error_mentioning([&] { run_function_benchmark(o); }, {"must include random"});
  o = small_suite();
  o.functions = {"nope"};
  expect_error_mentioning([&] { run_function_benchmark(o); }, {"'nope' is unknown"});
  o = small_suite();
  o.optimizers = {"random", "simulated-annealing"};
  expect_error_mentioning([&] { run_function_benchmark(o); }, {"simulated-annealing"});
  o = small_suite();
  o.dimensions = {1};
  expect_error_mentioning([&] { run_function_benchmark(o); }, {"dimension 1 is below 2"});
}

}  // namespace
}  // namespace wbtune::evaluation
