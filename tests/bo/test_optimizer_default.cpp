// The `default` preset on standard test functions: median simple regret over 20 seeds after
// 30 evaluations must stay below thresholds set from measurement (the benchmark
// `wbtune bench bo` runs the 10 + 40 evaluation protocol on Branin and Hartmann-6).
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/benchmark_functions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace wbtune::bo;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Best value found minus the known minimum, after `evaluations` evaluations, no default point.
double regret(const BenchmarkFunction& function, std::uint64_t seed, int evaluations, int initial_points = -1) {
  Settings settings = default_settings();
  settings.seed = seed;
  if (initial_points >= 0) settings.initial_points = initial_points;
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
// Measured medians: Branin 5.6e-4, six-hump camel 2.7e-3, Hartmann-3 4.3e-6 (the preset
// before output warping, the learned mean and the length-scale prior: 2.6e-4, 2.6e-2 and
// 4.8e-3). Thresholds: Branin kept, the others about 4x above the measurement.
constexpr int kSeeds = 20;
constexpr double kBraninThreshold = 1e-3;
constexpr double kCamelThreshold = 0.01;
constexpr double kHartmann3Threshold = 2e-5;

}  // namespace

TEST(DefaultPreset, BraninMedianRegretAfter30Evaluations) {
  const double r = median_regret(branin(), kSeeds, 30);
  RecordProperty("median_regret", std::to_string(r));
  EXPECT_LT(r, kBraninThreshold);
}

// Convergence into a minimum, `bench bo`'s protocol (10 Sobol + 40 BO evaluations) on its
// first 5 seeds. Regret below 1e-6 needs the GP to resolve cost differences far below the
// old diagonal floor (noise 1e-8 + jitter 1e-10, i.e. posterior sd ~1e-3 in Branin's units)
// and the acquisition search to find the narrow EI peak beside the incumbent. Measured
// median: 2.6e-7 (before both fixes: 3.1e-6). About 5 s.
TEST(DefaultPreset, BraninConvergesBelow1e6With10Plus40Evaluations) {
  std::vector<double> regrets;
  for (std::uint64_t seed = 100; seed < 105; ++seed) regrets.push_back(regret(branin(), seed, 50, 10));
  const double r = median(regrets);
  RecordProperty("median_regret", std::to_string(r));
  EXPECT_LT(r, 1e-6);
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

TEST(DefaultPreset, PredictionsMapBackThroughTheOutputWarping) {
  // Skewed costs (a quartic bowl, values from 0.1 to about 100) make the warping active; with
  // a tiny fixed noise the GP interpolates, so predicting at a sample must give its cost back.
  Settings settings = default_settings();
  settings.likelihood.learn_noise = false;
  settings.noise_variance = 1e-10;
  settings.initial_points = 12;
  const SearchSpace space(Eigen::Vector2d(-2.0, -2.0), Eigen::Vector2d(2.0, 2.0));
  BayesianOptimizer bo(space, settings);
  auto f = [](const Eigen::VectorXd& x) { return 0.1 + std::pow(x.squaredNorm(), 2) + x[0]; };
  for (int i = 0; i < 16; ++i) {
    const Eigen::VectorXd x = bo.suggest();
    bo.observe(x, f(x));
  }
  Eigen::MatrixXd points(static_cast<Eigen::Index>(bo.evaluation_count()), 2);
  for (std::size_t i = 0; i < bo.evaluation_count(); ++i)
    points.row(static_cast<Eigen::Index>(i)) = bo.observations()[i].x.transpose();
  Eigen::VectorXd mean, variance;
  bo.predict(points, mean, variance);
  for (std::size_t i = 0; i < bo.evaluation_count(); ++i) {
    const double y = bo.observations()[i].y;
    EXPECT_NEAR(mean[static_cast<Eigen::Index>(i)], y, 1e-4 * (1.0 + std::abs(y))) << "sample " << i;
    EXPECT_LT(variance[static_cast<Eigen::Index>(i)], 1e-6 * (1.0 + y * y));
  }
  // The last BO suggestion reports the posterior in cost units, as predict() does.
  bo.suggest();
  ASSERT_TRUE(bo.last_bo_suggestion().has_value());
  const BoSuggestion& s = *bo.last_bo_suggestion();
  bo.predict(s.x.transpose(), mean, variance);
  EXPECT_NEAR(s.mean, mean[0], 1e-9 * (1.0 + std::abs(mean[0])));
  EXPECT_NEAR(s.variance, variance[0], 1e-9 * (1.0 + variance[0]));
}
