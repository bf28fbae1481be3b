// The factorised grid posterior (per-axis kernel tables + blocked triangular solve) against
// the plain per-point GaussianProcess::predict, and the grid acquisition argmin against a
// brute-force argmin over the plain posterior, on random problems.
#include "wbtune/bo/acquisition_search.hpp"
#include "wbtune/bo/grid_posterior.hpp"
#include "wbtune/bo/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace wbtune::bo;

namespace {

// n random samples of a smooth function in the unit cube; a sample sits on a grid point so
// the variance there is ~0 (the case where rounding matters most).
GaussianProcess random_gp(const Kernel& kernel, const Grid& grid, int n, double noise, Random& random) {
  const int dim = grid.dimension();
  Eigen::MatrixXd x(n, dim);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) x(i, d) = random.uniform();
    if (i == 0) x.row(0) = grid.unit_point(grid.size() / 3).transpose();
    y[i] = std::sin(3.0 * x(i, 0)) + x.row(i).squaredNorm() + 0.1 * random.normal();
  }
  GaussianProcess gp(dim, kernel, noise, 0.2, 1e-10);
  gp.set_samples(x, y);
  return gp;
}

void plain_posterior(const GaussianProcess& gp, const Grid& grid, Eigen::VectorXd& mean, Eigen::VectorXd& variance) {
  Eigen::MatrixXd points(grid.size(), grid.dimension());
  grid.unit_points(0, static_cast<Eigen::Index>(grid.size()), points);
  mean.resize(points.rows());
  variance.resize(points.rows());
  gp.predict(points, mean, variance);
}

void expect_matches_plain(const GaussianProcess& gp, const Grid& grid, bool factorised) {
  const GridPosterior posterior(gp, grid);
  EXPECT_EQ(posterior.factorised(), factorised);
  Eigen::VectorXd mean_ref, var_ref;
  plain_posterior(gp, grid, mean_ref, var_ref);
  const auto size = static_cast<Eigen::Index>(grid.size());
  Eigen::VectorXd mean(size), variance(size);
  posterior.predict(0, size, mean, variance);
  const double prior = gp.prior_variance();
  for (Eigen::Index i = 0; i < size; ++i) {
    ASSERT_NEAR(mean[i], mean_ref[i], 1e-9 * (1.0 + std::abs(mean_ref[i]))) << "grid point " << i;
    ASSERT_NEAR(variance[i], var_ref[i], 1e-9 * prior) << "grid point " << i;
  }
  // A range that starts and ends mid-row exercises the odometer start and the block ends.
  const Eigen::Index first = size / 5 + 1;
  const Eigen::Index count = size - first - size / 10;
  Eigen::VectorXd mean_part(count), variance_part(count);
  posterior.predict(first, count, mean_part, variance_part);
  for (Eigen::Index i = 0; i < count; ++i) {
    ASSERT_NEAR(mean_part[i], mean_ref[first + i], 1e-9 * (1.0 + std::abs(mean_ref[first + i])));
    ASSERT_NEAR(variance_part[i], var_ref[first + i], 1e-9 * prior);
  }
}

}  // namespace

TEST(GridPosterior, FactorisedSquaredExponentialEqualsPerPointPredictionArdAndIsotropic) {
  Random random(4242);
  const Grid grid({13, 11, 9});  // 1287 points: more than one block, unequal axes
  ASSERT_GT(grid.size(), GridPosterior::block_points);
  Eigen::VectorXd lengths(3);
  lengths << 0.15, 0.4, 0.9;
  expect_matches_plain(random_gp(Kernel(KernelType::squared_exponential, lengths, 1.7), grid, 25, 0.0, random), grid, true);
  expect_matches_plain(
      random_gp(Kernel(KernelType::squared_exponential, Eigen::VectorXd::Constant(1, 0.3), 0.6), grid, 18, 1e-3, random),
      grid, true);
}

TEST(GridPosterior, OtherKernelsFallBackToThePlainPath) {
  Random random(7);
  const Grid grid({6, 5});
  expect_matches_plain(random_gp(Kernel(KernelType::matern52, Eigen::VectorXd::Constant(2, 0.3), 1.0), grid, 8, 0.0, random),
                       grid, false);
}

TEST(GridPosterior, GridArgminEqualsBruteForceOverThePlainPosterior) {
  Random random(99);
  const Grid grid({20, 20, 20, 20});  // the paper's 4-D grid
  Eigen::VectorXd lengths(4);
  lengths << 0.2, 0.35, 0.5, 0.25;
  const GaussianProcess gp = random_gp(Kernel(KernelType::squared_exponential, lengths, 1.0), grid, 30, 0.0, random);
  AcquisitionSettings settings;
  settings.type = AcquisitionType::lcb_variance;
  const Acquisition acquisition(settings, 5, 4, 0.0);
  const AcquisitionMinimum fast = minimize_on_grid(gp, acquisition, grid);

  Eigen::VectorXd mean, variance;
  plain_posterior(gp, grid, mean, variance);
  Eigen::Index best = -1;
  double best_value = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < mean.size(); ++i) {
    const double value = acquisition.value(mean[i], variance[i]);
    if (value < best_value) {
      best_value = value;
      best = i;
    }
  }
  EXPECT_EQ(fast.grid_index, best);
  EXPECT_NEAR(fast.value, best_value, 1e-10);
  EXPECT_NEAR(fast.mean, mean[best], 1e-10);
  EXPECT_NEAR(fast.variance, variance[best], 1e-10);
  EXPECT_TRUE(fast.unit_point.isApprox(grid.unit_point(best)));
}
