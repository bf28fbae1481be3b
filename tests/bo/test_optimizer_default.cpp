// The `default` preset on standard test functions: median simple regret over 20 seeds after
// 30 evaluations must stay below thresholds set from measurement (the benchmark
// `wbtune bench bo` runs the 10 + 40 evaluation protocol on Branin and Hartmann-6).
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/benchmark_functions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace wbtune::bo;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Best value found minus the known minimum, after `evaluations` evaluations, no default point.
double regret(const BenchmarkFunction& function, std::uint64_t seed, int evaluations) {
  Settings settings = default_settings();
  settings.seed = seed;
  BayesianOptimizer bo(SearchSpace(function.lower, function.upper), settings);
  for (int i = 0; i < evaluations; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, function.f(x));
  }
  return bo.best().y - function.minimum;
}

double median_regret(const BenchmarkFunction& function, int seeds, int evaluations) {
  std::vector<double> regrets;
  for (int s = 0; s < seeds; ++s) regrets.push_back(regret(function, 1000 + static_cast<std::uint64_t>(s), evaluations));
  return median(regrets);
}

// 20 seeds, 30 evaluations (5 shifted-Sobol points, then 25 BO steps), no default point.
// Measured medians: Branin 2.6e-4, six-hump camel 2.6e-2, Hartmann-3 4.8e-3; thresholds
// leave a margin of about 4x.
constexpr int kSeeds = 20;
constexpr double kBraninThreshold = 1e-3;
constexpr double kCamelThreshold = 0.1;
constexpr double kHartmann3Threshold = 0.02;

}  // namespace

TEST(DefaultPreset, BraninMedianRegretAfter30Evaluations) {
  const double r = median_regret(branin(), kSeeds, 30);
  RecordProperty("median_regret", std::to_string(r));
  EXPECT_LT(r, kBraninThreshold);
}

TEST(DefaultPreset, SixHumpCamelMedianRegretAfter30Evaluations) {
  const double r = median_regret(six_hump_camel(), kSeeds, 30);
  RecordProperty("median_regret", std::to_string(r));
  EXPECT_LT(r, kCamelThreshold);
}

TEST(DefaultPreset, Hartmann3MedianRegretAfter30Evaluations) {
  const double r = median_regret(hartmann3(), kSeeds, 30);
  RecordProperty("median_regret", std::to_string(r));
  EXPECT_LT(r, kHartmann3Threshold);
}

TEST(DefaultPreset, WorksWithoutAGridInTwentyDimensions) {
  // A 20-D sphere: the paper's grid would need 20^20 points; the continuous search must still
  // improve on the best of the 10 initial points within 15 iterations (measured: by 16 %).
  const int d = 20;
  Settings settings = default_settings();
  settings.initial_points = 10;
  BayesianOptimizer bo(SearchSpace(Eigen::VectorXd::Zero(d), Eigen::VectorXd::Ones(d)), settings);
  auto f = [&](const Eigen::VectorXd& x) { return (x.array() - 0.3).square().sum(); };
  double best_initial = 1e300;
  for (int i = 0; i < 10; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f(x));
    best_initial = std::min(best_initial, f(x));
  }
  for (int i = 0; i < 15; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f(x));
  }
  EXPECT_LT(bo.best().y, 0.9 * best_initial);
}
