// NLopt's derivative-free algorithms behind the ask-tell interface: each finds the known
// optimum of a bounded quadratic (inside the box, and on its boundary) and the global
// algorithms Branin's; runs are deterministic for a seed; the nominal point costs no trial;
// a converged run restarts; destroying the optimiser mid-run stops NLopt's thread cleanly.
#include "../common/expect_error.hpp"
#include "wbtune/bo/benchmark_functions.hpp"
#include "wbtune/optimizers/nlopt_optimizer.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

namespace wbtune::optimizers {
namespace {

using Function = std::function<double(const Eigen::VectorXd&)>;

const std::vector<NloptAlgorithm> kAll{NloptAlgorithm::bobyqa, NloptAlgorithm::sbplx, NloptAlgorithm::nelder_mead,
                                       NloptAlgorithm::crs2, NloptAlgorithm::direct_l};

// An ill-scaled quadratic with its minimum 2.0 at (0.3, -0.7, 1.2), inside [-1, 2]^3.
double quadratic(const Eigen::VectorXd& x) {
  return 2.0 + std::pow(x(0) - 0.3, 2) + 4.0 * std::pow(x(1) + 0.7, 2) + 0.5 * std::pow(x(2) - 1.2, 2) +
         0.5 * (x(0) - 0.3) * (x(1) + 0.7);
}

// Runs the ask-tell loop for `trials` suggestions; returns the suggested points.
std::vector<Eigen::VectorXd> run(NloptOptimizer& optimizer, const Function& f, int trials) {
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < trials && optimizer.stop_reason().empty(); ++i) {
    points.push_back(optimizer.suggest());
    optimizer.observe(points.back(), f(points.back()));
  }
  return points;
}

TEST(NloptOptimizer, NamesRoundTrip) {
  for (NloptAlgorithm a : kAll) EXPECT_EQ(nlopt_algorithm_from_name(nlopt_algorithm_name(a)), a);
  EXPECT_FALSE(nlopt_algorithm_from_name("cobyla"));
}

TEST(NloptOptimizer, EveryAlgorithmFindsTheQuadraticsMinimumInsideTheBox) {
  const Eigen::VectorXd lower = Eigen::Vector3d::Constant(-1.0), upper = Eigen::Vector3d::Constant(2.0);
  const Eigen::Vector3d optimum(0.3, -0.7, 1.2);
  for (NloptAlgorithm a : kAll) {
    // The global algorithms sample the whole box first, so they get a larger budget.
    const bool global = a == NloptAlgorithm::crs2 || a == NloptAlgorithm::direct_l;
    NloptOptimizer optimizer(a, lower, upper, Eigen::Vector3d(1.5, 1.5, -0.5), 3);
    const std::vector<Eigen::VectorXd> points = run(optimizer, quadratic, global ? 1500 : 400);
    for (const Eigen::VectorXd& x : points)
      ASSERT_TRUE((x.array() >= lower.array()).all() && (x.array() <= upper.array()).all()) << nlopt_algorithm_name(a);
    const Eigen::VectorXd best = optimizer.recommendation();
    EXPECT_NEAR(quadratic(best), 2.0, 1e-5) << nlopt_algorithm_name(a);
    EXPECT_LT((best - optimum).cwiseAbs().maxCoeff(), 5e-3) << nlopt_algorithm_name(a);
  }
}

TEST(NloptOptimizer, LocalAlgorithmsFindTheOptimumOnTheBoundary) {
  // The same quadratic over [-1, 0]^3. x2 is decoupled and wants 1.2: x2 = 0. The unconstrained
  // (x0, x1) = (0.3, -0.7) has x0 > 0, so x0 = 0 is active (KKT: df/dx0 = 2(-0.3) + 0.5 v < 0
  // there), and on x0 = 0, d/dv [4 v^2 - 0.15 v] = 0 gives v = x1 + 0.7 = 0.01875.
  const Eigen::VectorXd lower = Eigen::Vector3d::Constant(-1.0), upper = Eigen::Vector3d::Zero();
  const Eigen::Vector3d optimum(0.0, -0.7 + 0.01875, 0.0);
  for (NloptAlgorithm a : {NloptAlgorithm::bobyqa, NloptAlgorithm::sbplx, NloptAlgorithm::nelder_mead}) {
    NloptOptimizer optimizer(a, lower, upper, Eigen::Vector3d(-0.5, -0.5, -0.5), 1);
    run(optimizer, quadratic, 600);
    EXPECT_LT((optimizer.recommendation() - optimum).cwiseAbs().maxCoeff(), 2e-3) << nlopt_algorithm_name(a);
  }
}

TEST(NloptOptimizer, GlobalAlgorithmsFindBraninsGlobalMinimum) {
  const bo::BenchmarkFunction branin = bo::branin();
  for (NloptAlgorithm a : {NloptAlgorithm::crs2, NloptAlgorithm::direct_l}) {
    NloptOptimizer optimizer(a, branin.lower, branin.upper, std::nullopt, 2);
    run(optimizer, branin.f, 1000);
    EXPECT_NEAR(branin.f(optimizer.recommendation()), branin.minimum, 1e-3) << nlopt_algorithm_name(a);
  }
}

TEST(NloptOptimizer, SameSeedSameRunAndCrs2DependsOnTheSeed) {
  const bo::BenchmarkFunction branin = bo::branin();
  const auto trace = [&](NloptAlgorithm a, std::uint64_t seed, int trials = 60) {
    NloptOptimizer optimizer(a, branin.lower, branin.upper, Eigen::Vector2d(2.0, 3.0), seed);
    return run(optimizer, branin.f, trials);
  };
  for (NloptAlgorithm a : kAll) EXPECT_EQ(trace(a, 4), trace(a, 4)) << nlopt_algorithm_name(a);
  EXPECT_NE(trace(NloptAlgorithm::crs2, 4), trace(NloptAlgorithm::crs2, 5));
  // NLopt's generator keeps 32 bits of its seed; the high half must still count (the
  // benchmark's held-out seeds differ from the tuning ones by 2^63). The first 10 points come
  // from CRS2's initial population, before any restart could draw from wbtune's own stream.
  const auto first_points = [&](std::uint64_t seed) { return trace(NloptAlgorithm::crs2, seed, 10); };
  EXPECT_NE(first_points(4), first_points(4 + (std::uint64_t{1} << 63)));
  EXPECT_NE(first_points(4), first_points(4 + (std::uint64_t{1} << 32)));
}

TEST(NloptOptimizer, TheObservedNominalPointCostsNoTrial) {
  // The local algorithms evaluate their start point first; observed before, it is answered
  // from the cache and never handed out again.
  const Eigen::VectorXd lower = Eigen::Vector3d::Constant(-1.0), upper = Eigen::Vector3d::Constant(2.0);
  const Eigen::Vector3d nominal(1.0, 1.2, 0.4);
  for (NloptAlgorithm a : {NloptAlgorithm::bobyqa, NloptAlgorithm::sbplx, NloptAlgorithm::nelder_mead}) {
    NloptOptimizer optimizer(a, lower, upper, nominal, 1);
    optimizer.observe(nominal, quadratic(nominal));
    const std::vector<Eigen::VectorXd> points = run(optimizer, quadratic, 20);
    for (const Eigen::VectorXd& x : points) EXPECT_GT((x - nominal).cwiseAbs().maxCoeff(), 1e-9) << nlopt_algorithm_name(a);
    EXPECT_GE(optimizer.cache_hits(), 1) << nlopt_algorithm_name(a);
  }
}

TEST(NloptOptimizer, AConvergedRunRestartsFromANewPoint) {
  // BOBYQA reaches xtol on the quadratic within a few hundred evaluations; the optimiser then
  // starts it again, so the caller keeps getting new points.
  const Eigen::VectorXd lower = Eigen::Vector3d::Constant(-1.0), upper = Eigen::Vector3d::Constant(2.0);
  NloptOptimizer optimizer(NloptAlgorithm::bobyqa, lower, upper, std::nullopt, 1);
  const std::vector<Eigen::VectorXd> points = run(optimizer, quadratic, 2000);
  EXPECT_EQ(points.size(), 2000u);
  EXPECT_GE(optimizer.restarts(), 1);
  EXPECT_TRUE(optimizer.stop_reason().empty()) << optimizer.stop_reason();
}

TEST(NloptOptimizer, DestroyingMidRunStopsTheWorkerThread) {
  for (NloptAlgorithm a : kAll) {
    NloptOptimizer optimizer(a, Eigen::Vector2d(-5, 0), Eigen::Vector2d(10, 15), std::nullopt, 1);
    const Eigen::VectorXd x = optimizer.suggest();  // NLopt now waits inside its callback
    optimizer.observe(x, 1.0);
    optimizer.suggest();
    // Leaving the scope must not hang or leak: the destructor forces NLopt to stop.
  }
  {
    NloptOptimizer never_started(NloptAlgorithm::sbplx, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), std::nullopt, 1);
  }
  SUCCEED();
}

TEST(NloptOptimizer, RejectsBadInput) {
  expect_error_mentioning([] { NloptOptimizer(NloptAlgorithm::sbplx, Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 1), std::nullopt, 1); },
                          {"sbplx", "variable 1"});
  expect_error_mentioning([] { NloptOptimizer(NloptAlgorithm::bobyqa, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), std::nullopt, 1); },
                          {"bobyqa", "at least 2 variables"});
  NloptOptimizer optimizer(NloptAlgorithm::sbplx, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), std::nullopt, 1);
  const Eigen::VectorXd x = optimizer.suggest();
  expect_error_mentioning([&] { optimizer.observe(x + Eigen::Vector2d(0.01, 0), 1.0); }, {"other than the one suggested"});
  expect_error_mentioning([&] { optimizer.observe(x, std::nan("")); }, {"not finite"});
}

}  // namespace
}  // namespace wbtune::optimizers
