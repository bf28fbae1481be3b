// CMA-ES against its known behaviour: the tutorial's default strategy parameters, linear
// convergence on the sphere with a shrinking step size, the Rosenbrock valley followed to
// (1, ..., 1), bounds that are never left, and the ask-tell protocol.
#include "../common/expect_error.hpp"
#include "wbtune/optimizers/cmaes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace wbtune::optimizers {
namespace {

using Function = std::function<double(const Eigen::VectorXd&)>;

double sphere(const Eigen::VectorXd& x) { return (x.array() - 1.0).square().sum(); }

double rosenbrock(const Eigen::VectorXd& x) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    sum += 100.0 * std::pow(x(i + 1) - x(i) * x(i), 2) + std::pow(1.0 - x(i), 2);
  return sum;
}

// Runs ask-tell until f < target or the budget is spent; returns the evaluations used.
int run_until(CmaEs& es, const Function& f, double target, int budget) {
  for (int evaluations = 1; evaluations <= budget; ++evaluations) {
    const Eigen::VectorXd x = es.suggest();
    const double y = f(x);
    es.observe(x, y);
    if (y < target) return evaluations;
    if (!es.stop_reason().empty()) return budget + 1;
  }
  return budget + 1;
}

TEST(Cmaes, DefaultStrategyParametersAreTheTutorials) {
  // n = 10: lambda = 4 + floor(3 ln 10) = 10, mu = 5, and the log-linear weights
  // w_i ~ ln(5.5) - ln(i) give mu_eff = 3.1672 (Hansen's tutorial, Table 1).
  const CmaEs es(Eigen::VectorXd::Zero(10), Eigen::VectorXd::Ones(10), std::nullopt, 1);
  EXPECT_EQ(es.population(), 10);
  EXPECT_EQ(es.parents(), 5);
  EXPECT_NEAR(es.effective_parents(), 3.1672, 1e-4);
  const CmaEs two(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2), std::nullopt, 1);
  EXPECT_EQ(two.population(), 6);  // 4 + floor(3 ln 2)
  EXPECT_EQ(two.parents(), 3);
}

TEST(Cmaes, SphereInTenDimensionsReachesOneEMinusEightInTheKnownNumberOfEvaluations) {
  // Box [-20, 20]^10 (the optimum at (1, ..., 1) is far from the bounds), mean started at
  // (5, ..., 5), sigma 2 (0.05 of the range). From f = 160 to 1e-8 is 23.5 in ln f. The
  // (5/5_w, 10)-ES gains at most about 0.03 in ln f per evaluation at its optimal step size
  // (progress rate ~1.45 per generation in ln distance / n), so fewer than about 800
  // evaluations would be a counting bug; CSA keeps the step size below that optimum and
  // needs about twice as many (about 1500 here, linear convergence throughout).
  std::vector<int> evaluations;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CmaesSettings settings;
    settings.initial_sigma = 0.05;
    CmaEs es(Eigen::VectorXd::Constant(10, -20.0), Eigen::VectorXd::Constant(10, 20.0), Eigen::VectorXd::Constant(10, 5.0),
             seed, settings);
    const int used = run_until(es, sphere, 1e-8, 5000);
    evaluations.push_back(used);
    EXPECT_LE(used, 5000) << "seed " << seed;
    // The step size shrank with the distance to the optimum (about sqrt(f) / n).
    EXPECT_LT(es.sigma(), 1e-3 * settings.initial_sigma) << "seed " << seed;
    EXPECT_LT((es.mean().array() - 1.0).abs().maxCoeff(), 1e-3) << "seed " << seed;
    EXPECT_EQ(es.projected_candidates(), 0);
  }
  std::sort(evaluations.begin(), evaluations.end());
  EXPECT_GT(evaluations[2], 800);
  EXPECT_LT(evaluations[2], 2500);
}

TEST(Cmaes, SigmaShrinksSteadilyOnTheSphere) {
  // Linear convergence: sigma falls by a roughly constant factor per generation, so its log
  // decreases over every block of 20 generations.
  CmaesSettings settings;
  settings.initial_sigma = 0.05;
  CmaEs es(Eigen::VectorXd::Constant(5, -20.0), Eigen::VectorXd::Constant(5, 20.0), Eigen::VectorXd::Constant(5, 5.0), 3,
           settings);
  std::vector<double> sigmas;
  while (es.generation() < 100) {
    const Eigen::VectorXd x = es.suggest();
    const int before = es.generation();
    es.observe(x, sphere(x));
    if (es.generation() != before && es.generation() % 20 == 0) sigmas.push_back(es.sigma());
  }
  ASSERT_EQ(sigmas.size(), 5u);
  for (std::size_t k = 1; k < sigmas.size(); ++k) EXPECT_LT(sigmas[k], 0.3 * sigmas[k - 1]) << "block " << k;
}

TEST(Cmaes, RosenbrockConvergesToAllOnes) {
  for (int n : {2, 4}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      CmaEs es(Eigen::VectorXd::Constant(n, -3.0), Eigen::VectorXd::Constant(n, 3.0), Eigen::VectorXd::Zero(n), seed);
      run_until(es, rosenbrock, 1e-12, 20000);
      EXPECT_LT(es.best_cost(), 1e-10) << "n " << n << " seed " << seed;
      EXPECT_LT((es.recommendation().array() - 1.0).abs().maxCoeff(), 1e-4) << "n " << n << " seed " << seed;
    }
  }
}

TEST(Cmaes, StaysInsideTheBoxAndConvergesToTheBoundWhenTheOptimumIsOutside) {
  // Sphere centred at (1, 1, 1) over the box [-2, 0.5]^3: the constrained optimum is the corner
  // (0.5, 0.5, 0.5), f = 0.75.
  CmaEs es(Eigen::VectorXd::Constant(3, -2.0), Eigen::VectorXd::Constant(3, 0.5), Eigen::VectorXd::Constant(3, -1.5), 7);
  for (int i = 0; i < 3000 && es.stop_reason().empty(); ++i) {
    const Eigen::VectorXd x = es.suggest();
    ASSERT_TRUE((x.array() >= -2.0).all() && (x.array() <= 0.5).all()) << x.transpose();
    es.observe(x, sphere(x));
  }
  EXPECT_NEAR(es.best_cost(), 0.75, 1e-4);
  EXPECT_LT((es.recommendation().array() - 0.5).abs().maxCoeff(), 1e-4);
}

TEST(Cmaes, AskTellProtocol) {
  const Eigen::VectorXd lower = Eigen::Vector2d(0.0, -1.0), upper = Eigen::Vector2d(2.0, 1.0);
  const Eigen::VectorXd nominal = Eigen::Vector2d(1.5, 0.5);
  CmaEs es(lower, upper, nominal, 11);
  // The nominal trial, observed before any suggestion, only counts for the best point.
  es.observe(nominal, 3.0);
  EXPECT_EQ(es.recommendation(), nominal);
  const Eigen::VectorXd first = es.suggest();
  EXPECT_EQ(es.suggest(), first);  // idempotent until observed
  expect_error_mentioning([&] { es.observe(first + Eigen::Vector2d(0.1, 0.0), 1.0); }, {"other than the one suggested"});
  // One generation: lambda = 6 candidates, then the distribution moves.
  es.observe(first, 5.0);
  for (int k = 1; k < es.population(); ++k) {
    EXPECT_EQ(es.generation(), 0);
    const Eigen::VectorXd x = es.suggest();
    es.observe(x, 5.0 + k);
  }
  EXPECT_EQ(es.generation(), 1);
  EXPECT_EQ(es.recommendation(), nominal);  // still the best observed
  expect_error_mentioning([&] { es.observe(Eigen::Vector3d::Zero(), 1.0); }, {"3 values", "expected 2"});
  expect_error_mentioning([&] { es.observe(es.suggest(), std::nan("")); }, {"not finite"});
}

TEST(Cmaes, SameSeedSameRunOtherSeedOtherRun) {
  const auto trace = [](std::uint64_t seed) {
    CmaEs es(Eigen::VectorXd::Constant(3, -1.0), Eigen::VectorXd::Constant(3, 1.0), std::nullopt, seed);
    std::vector<Eigen::VectorXd> xs;
    for (int i = 0; i < 40; ++i) {
      xs.push_back(es.suggest());
      es.observe(xs.back(), sphere(xs.back()));
    }
    return xs;
  };
  EXPECT_EQ(trace(5), trace(5));
  EXPECT_NE(trace(5), trace(6));
}

// Batches (optimize --parallel): candidates of one generation, never past its end, observed in
// order; the run is the one suggest() gives point by point.
TEST(Cmaes, BatchesAreTheGenerationsCandidatesInOrder) {
  const auto run = [](int width) {
    CmaEs es(Eigen::VectorXd::Constant(3, -1.0), Eigen::VectorXd::Constant(3, 1.0), std::nullopt, 5);
    std::vector<Eigen::VectorXd> xs;
    std::vector<int> sizes;
    while (xs.size() < 40) {
      const int generation = es.generation();
      const std::vector<Suggestion> batch = es.suggest_batch(width);
      sizes.push_back(static_cast<int>(batch.size()));
      for (const Suggestion& s : batch) {
        EXPECT_EQ(es.generation(), generation) << "a batch stays within one generation";
        xs.push_back(s.omega);
        es.observe(s.omega, sphere(s.omega));
      }
    }
    return std::pair(xs, sizes);
  };
  const auto [one, ones] = run(1);
  const auto [four, fours] = run(4);
  EXPECT_EQ(std::vector<Eigen::VectorXd>(one.begin(), one.begin() + 40), std::vector<Eigen::VectorXd>(four.begin(), four.begin() + 40));
  // lambda = 4 + floor(3 ln 3) = 7: batches of 4 and 3, then again.
  ASSERT_GE(fours.size(), 4u);
  EXPECT_EQ(std::vector<int>(fours.begin(), fours.begin() + 4), (std::vector<int>{4, 3, 4, 3}));
  CmaEs es(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), std::nullopt, 1);
  const std::vector<Suggestion> batch = es.suggest_batch(2);
  expect_error_mentioning([&] { es.observe(batch[1].omega, 1.0); }, {"other than the one suggested"});
  expect_error_mentioning([&] { es.suggest_batch(0); }, {"at least 1"});
}

TEST(Cmaes, RejectsBadInput) {
  expect_error_mentioning([] { CmaEs(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1), std::nullopt, 1); },
                          {"variable 1", "[1, 1]"});
  expect_error_mentioning([] { CmaEs(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 0), 1); },
                          {"outside the bounds"});
  CmaesSettings bad;
  bad.initial_sigma = -1.0;
  expect_error_mentioning([&] { CmaEs(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), std::nullopt, 1, bad); },
                          {"initial_sigma"});
}

}  // namespace
}  // namespace wbtune::optimizers
