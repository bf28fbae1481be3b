// GP posterior against values worked out by hand, the incremental Cholesky factor against a
// from-scratch factorisation, and posterior gradients against finite differences.
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/bo/random.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

using namespace wbtune::bo;

namespace {

Kernel se(double l, double s2 = 1.0) { return Kernel(KernelType::squared_exponential, Eigen::VectorXd::Constant(1, l), s2); }

Eigen::MatrixXd random_points(Random& random, int n, int d) {
  Eigen::MatrixXd x(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) x(i, j) = random.uniform();
  return x;
}

double predict_mean(const GaussianProcess& gp, const Eigen::VectorXd& x) {
  double m, v;
  Eigen::VectorXd gm, gv;
  gp.predict_with_gradient(x, m, v, gm, gv);
  return m;
}

double predict_variance(const GaussianProcess& gp, const Eigen::VectorXd& x) {
  double m, v;
  Eigen::VectorXd gm, gv;
  gp.predict_with_gradient(x, m, v, gm, gv);
  return v;
}

}  // namespace

TEST(GaussianProcess, OnePointMatchesHandComputation) {
  // SE, l = 1, s2 = 1, zero mean, sample (0, 1). At x = 1: k = e^-0.5, mean = k * 1,
  // variance = 1 - k^2 = 1 - e^-1.
  GaussianProcess gp(1, se(1.0), 0.0, 0.0, 0.0);
  gp.add_sample(Eigen::VectorXd::Constant(1, 0.0), 1.0);
  Eigen::VectorXd mean(1), variance(1);
  gp.predict(Eigen::MatrixXd::Constant(1, 1, 1.0), mean, variance);
  EXPECT_NEAR(mean[0], 0.6065306597126334, 1e-14);
  EXPECT_NEAR(variance[0], 0.6321205588285577, 1e-14);
  // At the sample itself the noise-free GP interpolates.
  gp.predict(Eigen::MatrixXd::Constant(1, 1, 0.0), mean, variance);
  EXPECT_NEAR(mean[0], 1.0, 1e-14);
  EXPECT_NEAR(variance[0], 0.0, 1e-14);
}

TEST(GaussianProcess, TwoPointsMatchHandComputation) {
  // Samples (0, 1) and (1, -1); a = k(0, 1) = e^-0.5, K = [[1, a], [a, 1]].
  // alpha = (1, -1) / (1 - a). At 0.5 both k = b = e^-0.125: mean = 0, var = 1 - 2b^2/(1 + a).
  // At 2: k = (e^-2, e^-0.5): mean = (e^-2 - e^-0.5)/(1 - a), var = 1 - (k1^2 + k2^2 - 2a k1 k2)/(1 - a^2).
  GaussianProcess gp(1, se(1.0), 0.0, 0.0, 0.0);
  gp.add_sample(Eigen::VectorXd::Constant(1, 0.0), 1.0);
  gp.add_sample(Eigen::VectorXd::Constant(1, 1.0), -1.0);
  Eigen::MatrixXd points(2, 1);
  points << 0.5, 2.0;
  Eigen::VectorXd mean(2), variance(2);
  gp.predict(points, mean, variance);
  EXPECT_NEAR(mean[0], 0.0, 1e-14);
  EXPECT_NEAR(variance[0], 0.030456370859785253, 1e-13);
  EXPECT_NEAR(mean[1], -1.1975402610325057, 1e-13);
  EXPECT_NEAR(variance[1], 0.5465723439598089, 1e-13);
}

TEST(GaussianProcess, ThreePointsMaternWithMeanAndNoiseMatchHandComputation) {
  // Matern 5/2 ARD l = (0.5, 0.8), s2 = 2, constant mean 1, noise 0.01; samples
  // (0.1,0.2)->1, (0.5,0.9)->2, (0.8,0.4)->0.5; solved with Cramer's rule on the 3x3 system.
  GaussianProcess gp(2, Kernel(KernelType::matern52, Eigen::Vector2d(0.5, 0.8), 2.0), 0.01, 1.0, 0.0);
  gp.add_sample(Eigen::Vector2d(0.1, 0.2), 1.0);
  gp.add_sample(Eigen::Vector2d(0.5, 0.9), 2.0);
  gp.add_sample(Eigen::Vector2d(0.8, 0.4), 0.5);
  EXPECT_NEAR(gp.kernel()(Eigen::Vector2d(0.4, 0.5), Eigen::Vector2d(0.1, 0.2)), 1.4044385155916848, 1e-14);
  Eigen::VectorXd mean(1), variance(1);
  gp.predict(Eigen::RowVector2d(0.4, 0.5), mean, variance);
  EXPECT_NEAR(mean[0], 1.4027076093431636, 1e-12);
  EXPECT_NEAR(variance[0], 0.33695506573034306, 1e-12);
}

TEST(GaussianProcess, IncrementalCholeskyEqualsFromScratchFactorisation) {
  Random random(3);
  const Eigen::MatrixXd x = random_points(random, 40, 3);
  Eigen::VectorXd y(40);
  for (int i = 0; i < 40; ++i) y[i] = std::sin(3.0 * x(i, 0)) + x(i, 1) * x(i, 2);
  const Kernel kernel(KernelType::matern52, Eigen::Vector3d(0.3, 0.5, 0.7), 1.5);
  GaussianProcess incremental(3, kernel, 1e-4, 0.2, 1e-10);
  for (int i = 0; i < 40; ++i) incremental.add_sample(x.row(i).transpose(), y[i]);
  GaussianProcess batch(3, kernel, 1e-4, 0.2, 1e-10);
  batch.set_samples(x, y);

  // Bit-identical to the batch build (the property save/restore relies on)...
  EXPECT_EQ(Eigen::MatrixXd(incremental.cholesky().matrix()), Eigen::MatrixXd(batch.cholesky().matrix()));
  // ...and equal to Eigen's own factorisation of K + (noise + jitter) I.
  Eigen::MatrixXd k(40, 40);
  kernel.cross_covariance(x, x, k);
  k.diagonal().array() += 1e-4 + incremental.jitter();
  const Eigen::MatrixXd reference = Eigen::LLT<Eigen::MatrixXd>(k).matrixL();
  EXPECT_LT((Eigen::MatrixXd(incremental.cholesky().matrix()) - reference).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd alpha = Eigen::LLT<Eigen::MatrixXd>(k).solve((y.array() - 0.2).matrix());
  EXPECT_LT((incremental.weights() - alpha).cwiseAbs().maxCoeff(), 1e-9 * alpha.cwiseAbs().maxCoeff());
}

TEST(GaussianProcess, RepeatedNoiseFreeSamplesEscalateJitterInsteadOfFailing) {
  GaussianProcess gp(1, se(0.5), 0.0, 0.0, 0.0);  // no jitter to begin with
  gp.add_sample(Eigen::VectorXd::Constant(1, 0.3), 1.0);
  gp.add_sample(Eigen::VectorXd::Constant(1, 0.3), 1.0);  // exactly singular K without jitter
  gp.add_sample(Eigen::VectorXd::Constant(1, 0.7), 2.0);
  EXPECT_GT(gp.jitter(), 0.0);
  EXPECT_EQ(gp.cholesky().size(), 3);
  Eigen::VectorXd mean(1), variance(1);
  gp.predict(Eigen::MatrixXd::Constant(1, 1, 0.3), mean, variance);
  EXPECT_NEAR(mean[0], 1.0, 1e-5);
}

TEST(GaussianProcess, ChunkedBatchPredictionEqualsPointwisePrediction) {
  Random random(5);
  const Eigen::MatrixXd x = random_points(random, 25, 2);
  GaussianProcess gp(2, Kernel(KernelType::squared_exponential, Eigen::Vector2d(0.2, 0.4), 1.0), 0.0, 0.0, 1e-10);
  for (int i = 0; i < 25; ++i) gp.add_sample(x.row(i).transpose(), x(i, 0) - x(i, 1));
  const Eigen::Index m = 3 * GaussianProcess::chunk_rows + 17;  // several chunks and a partial one
  const Eigen::MatrixXd points = random_points(random, static_cast<int>(m), 2);
  Eigen::VectorXd mean(m), variance(m);
  gp.predict(points, mean, variance);
  for (Eigen::Index i = 0; i < m; i += 101) {
    EXPECT_NEAR(mean[i], predict_mean(gp, points.row(i).transpose()), 1e-12);
    EXPECT_NEAR(variance[i], predict_variance(gp, points.row(i).transpose()), 1e-12);
  }
}

TEST(GaussianProcess, PosteriorGradientsMatchFiniteDifferences) {
  Random random(7);
  const Eigen::MatrixXd x = random_points(random, 12, 3);
  for (auto type : {KernelType::squared_exponential, KernelType::matern52}) {
    GaussianProcess gp(3, Kernel(type, Eigen::Vector3d(0.3, 0.6, 0.45), 1.7), 1e-3, 0.5, 1e-10);
    for (int i = 0; i < 12; ++i) gp.add_sample(x.row(i).transpose(), std::cos(4.0 * x(i, 0)) + x(i, 2));
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd p = random_points(random, 1, 3).row(0).transpose();
      double mean, variance;
      Eigen::VectorXd dmean, dvariance;
      gp.predict_with_gradient(p, mean, variance, dmean, dvariance);
      for (int d = 0; d < 3; ++d) {
        const double h = 1e-6;
        Eigen::VectorXd plus = p, minus = p;
        plus[d] += h;
        minus[d] -= h;
        const double fd_mean = (predict_mean(gp, plus) - predict_mean(gp, minus)) / (2 * h);
        const double fd_variance = (predict_variance(gp, plus) - predict_variance(gp, minus)) / (2 * h);
        EXPECT_NEAR(dmean[d], fd_mean, 1e-6 * (1.0 + std::abs(fd_mean))) << to_string(type);
        EXPECT_NEAR(dvariance[d], fd_variance, 1e-6 * (1.0 + std::abs(fd_variance))) << to_string(type);
      }
    }
  }
}
