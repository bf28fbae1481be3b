// The `paper` preset: Algorithm 1 of Lober et al. 2016 on a grid.
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/hyperparameter_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wbtune::bo;

TEST(PaperPreset, IsAlgorithmOneAsPublished) {
  const Settings s = paper_settings();
  EXPECT_EQ(s.kernel, KernelType::squared_exponential);
  EXPECT_EQ(s.mean, MeanType::zero);
  EXPECT_EQ(s.signal_variance, 1.0);
  EXPECT_EQ(s.noise_variance, 0.0);
  EXPECT_EQ(s.hyperparameters, HyperparameterPolicy::data_driven_length_scales);
  EXPECT_EQ(s.search, AcquisitionSearch::grid);
  EXPECT_EQ(s.grid_steps_per_dimension, 20);
  EXPECT_EQ(s.acquisition.type, AcquisitionType::lcb_variance);
  EXPECT_EQ(s.acquisition.kappa_schedule, KappaSchedule::paper_text);
  EXPECT_EQ(s.stopping.confidence_threshold, 99.0);
  EXPECT_EQ(s.stopping.max_iterations, 30);
  EXPECT_EQ(s.recommendation, RecommendationType::acquisition_argmin);
}

TEST(PaperPreset, DataDrivenLengthScalesAreFactorTimesSampleVarianceWithGuards) {
  Eigen::MatrixXd x(3, 3);
  // dimension 0: variance 0.25 (n - 1); 1: constant; 2: variance 0.0001 (below the floor)
  x << 0.0, 0.5, 0.49, 0.5, 0.5, 0.5, 1.0, 0.5, 0.51;
  const DataDrivenLengthScaleSettings settings{2.0, 0.4, 0.05};
  const Eigen::VectorXd l = data_driven_length_scales(x, settings);
  EXPECT_DOUBLE_EQ(l[0], 0.5);   // 2 x 0.25
  EXPECT_DOUBLE_EQ(l[1], 0.4);   // samples share one value
  EXPECT_DOUBLE_EQ(l[2], 0.05);  // 2 x 1e-4 raised to the floor
  EXPECT_EQ(data_driven_length_scales(x.topRows(1), settings), Eigen::Vector3d(0.4, 0.4, 0.4));
}

TEST(PaperPreset, WithOneSampleTheNextPointIsTheFarthestGridPoint) {
  // The obstacle scenario's space and waypoint, plus other starts in 2-D and 4-D. The cost
  // is normalised by the first cost, so the only sample has value 1.
  struct Case {
    Eigen::VectorXd lower, upper, start;
  };
  std::vector<Case> cases;
  cases.push_back({Eigen::Vector2d(0.0, 0.25), Eigen::Vector2d(0.25, 2.4), Eigen::Vector2d(0.12, 1.25)});
  cases.push_back({Eigen::Vector2d(0.0, 0.25), Eigen::Vector2d(0.25, 2.4), Eigen::Vector2d(0.2, 0.4)});
  cases.push_back({Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(0.9, -0.3)});
  Eigen::Vector4d lower4(2.0, -0.05, -0.05, -0.02), upper4(4.0, 0.05, 0.05, 0.02), start4(3.0, 0.0, 0.0, 0.0);
  start4 += Eigen::Vector4d(0.3, 0.01, -0.02, 0.005);
  cases.push_back({lower4, upper4, start4});
  for (const auto& c : cases) {
    const SearchSpace space(c.lower, c.upper);
    BayesianOptimizer bo(space, paper_settings(), c.start);
    EXPECT_EQ(bo.suggest(), c.start);  // Algorithm 1 starts from the default trajectory
    bo.observe(c.start, 1.0);
    const Eigen::VectorXd next = bo.suggest();
    // Brute force: farthest grid point from the start in the normalised space.
    const Grid& grid = *bo.grid();
    const Eigen::VectorXd start_unit = space.to_unit(c.start);
    double farthest = -1.0;
    Eigen::VectorXd expected;
    for (std::int64_t i = 0; i < grid.size(); ++i) {
      const Eigen::VectorXd p = grid.unit_point(i);
      const double distance = (p - start_unit).norm();
      if (distance > farthest) {
        farthest = distance;
        expected = p;
      }
    }
    EXPECT_LT((space.to_unit(next) - expected).norm(), 1e-12) << "start " << c.start.transpose();
    EXPECT_LT(bo.confidence(), 50.0);  // little is known that far away
  }
}

TEST(PaperPreset, FindsTheGridMinimumOfAQuadraticAndStopsByConfidence) {
  // Minimum exactly on grid point (7, 13) of the 20 x 20 grid over [-1, 1] x [0, 2].
  const Eigen::Vector2d optimum(-1.0 + 2.0 * 7.0 / 19.0, 2.0 * 13.0 / 19.0);
  auto cost = [&](const Eigen::VectorXd& x) { return 0.2 + (x - optimum).squaredNorm(); };
  const SearchSpace space(Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(1.0, 2.0));
  Settings settings = paper_settings();
  // The per-scenario factor of the data-driven rule: with 1 the length scales (~0.1) are too
  // short to cover the grid in 30 iterations; with >= 2.5 they grow so long after the corners
  // are sampled that C passes 99 % at a corner. 2 is the value that behaves (measured).
  settings.data_driven.factor = 2.0;
  const Eigen::Vector2d start(0.8, 0.2);
  BayesianOptimizer bo(space, settings, start);
  const double first_cost = cost(start);  // the caller normalises by the first cost (eq. 12)
  int evaluations = 0;
  while (true) {
    const Eigen::VectorXd x = bo.suggest();
    if (bo.should_stop()) break;
    bo.observe(x, cost(x) / first_cost);
    ++evaluations;
  }
  EXPECT_NE(bo.stop_reason().find("confidence"), std::string::npos) << bo.stop_reason();
  EXPECT_GE(bo.confidence(), 99.0);
  EXPECT_LT(bo.iteration_count(), 30);
  // The result is the LCB argmin grid point; the zero-mean prior and the variance bonus place it
  // on the optimum's grid cell or a direct neighbour (measured: one step in x1).
  const double step = 2.0 / 19.0;
  EXPECT_LE((bo.recommendation() - optimum).cwiseAbs().maxCoeff(), step + 1e-12) << bo.recommendation().transpose();
  EXPECT_LT(bo.best().y, 0.1);  // normalised cost: the start was 1
  RecordProperty("evaluations", evaluations);
}
