// Log marginal likelihood: value against the closed form for two points, analytic gradient
// against central finite differences, the maximum-likelihood fit against its start, the
// profiled constant mean, and the length-scale prior of the MAP fit.
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/bo/hyperparameter_policy.hpp"
#include "wbtune/bo/marginal_likelihood.hpp"

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace wbtune::bo;

namespace {

Eigen::MatrixXd random_points(Random& random, int n, int d) {
  Eigen::MatrixXd x(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) x(i, j) = random.uniform();
  return x;
}

}  // namespace

TEST(MarginalLikelihood, TwoPointValueMatchesClosedForm) {
  // SE l = 1, s2 = 1, noise 0.1, inputs 0 and 1, residual (1, -1): A = [[1.1, a], [a, 1.1]],
  // a = e^-0.5; r^T A^-1 r = 2 / (1.1 - a); log det A = log(1.1^2 - a^2).
  const LikelihoodModel model{KernelType::squared_exponential, 1, 0.0};
  Eigen::MatrixXd x(2, 1);
  x << 0.0, 1.0;
  const Eigen::Vector2d r(1.0, -1.0);
  const Eigen::Vector3d p(0.0, 0.0, std::log(0.1));
  const double a = std::exp(-0.5);
  const double expected = -0.5 * 2.0 / (1.1 - a) - 0.5 * std::log(1.1 * 1.1 - a * a) - std::log(2.0 * std::numbers::pi);
  EXPECT_NEAR(log_marginal_likelihood(model, x, r, p, nullptr), expected, 1e-13);
  // The GP's own value agrees.
  GaussianProcess gp(1, Kernel(KernelType::squared_exponential, Eigen::VectorXd::Ones(1), 1.0), 0.1, 0.0, 0.0);
  gp.set_samples(x, r);
  EXPECT_NEAR(gp.log_marginal_likelihood(), expected, 1e-13);
}

TEST(MarginalLikelihood, GradientMatchesFiniteDifferences) {
  Random random(11);
  const Eigen::MatrixXd x = random_points(random, 15, 3);
  Eigen::VectorXd r(15);
  for (int i = 0; i < 15; ++i) r[i] = std::sin(5.0 * x(i, 0)) + 0.5 * x(i, 1) - x(i, 2) * x(i, 2);
  struct Case {
    KernelType type;
    int length_scales;
  };
  for (const Case c : {Case{KernelType::squared_exponential, 1}, Case{KernelType::squared_exponential, 3},
                       Case{KernelType::matern52, 3}, Case{KernelType::matern52, 1}}) {
    const LikelihoodModel model{c.type, c.length_scales, 1e-10};
    Eigen::VectorXd p(c.length_scales + 2);
    for (int i = 0; i < c.length_scales; ++i) p[i] = std::log(0.2 + 0.15 * i);
    p[c.length_scales] = std::log(1.3);
    p[c.length_scales + 1] = std::log(0.02);
    Eigen::VectorXd gradient;
    log_marginal_likelihood(model, x, r, p, &gradient);
    for (Eigen::Index k = 0; k < p.size(); ++k) {
      const double h = 1e-5;
      Eigen::VectorXd plus = p, minus = p;
      plus[k] += h;
      minus[k] -= h;
      const double fd =
          (log_marginal_likelihood(model, x, r, plus, nullptr) - log_marginal_likelihood(model, x, r, minus, nullptr)) /
          (2 * h);
      EXPECT_NEAR(gradient[k], fd, 1e-6 * (1.0 + std::abs(fd))) << to_string(c.type) << " parameter " << k;
    }
  }
}

TEST(MarginalLikelihood, FitImprovesOnStartAndRespectsBounds) {
  // Data from a smooth function whose natural length scale is far from the poor start.
  Random random(13);
  const Eigen::MatrixXd x = random_points(random, 20, 2);
  Eigen::VectorXd y(20);
  for (int i = 0; i < 20; ++i) y[i] = std::sin(2.0 * x(i, 0)) + 0.1 * x(i, 1);
  y.array() -= y.mean();
  const Kernel start(KernelType::matern52, Eigen::Vector2d(0.02, 0.02), 0.05);
  LikelihoodFitSettings settings;
  const LikelihoodModel model{KernelType::matern52, 2, 1e-10};
  Eigen::Vector4d p0;
  p0 << std::log(0.02), std::log(0.02), std::log(0.05), std::log(1e-3);
  const double start_value = log_marginal_likelihood(model, x, y, p0, nullptr);
  Random fit_random(1);
  const FittedHyperparameters fit = fit_maximum_likelihood(start, 1e-3, x, y, 1e-10, settings, fit_random);
  EXPECT_GT(fit.log_likelihood, start_value + 10.0);
  for (int d = 0; d < 2; ++d) {
    EXPECT_GE(fit.kernel.length_scales()[d], settings.min_length_scale * (1 - 1e-12));
    EXPECT_LE(fit.kernel.length_scales()[d], settings.max_length_scale * (1 + 1e-12));
  }
  // The second input barely matters, so its length scale comes out longer than the first's.
  EXPECT_GT(fit.kernel.length_scales()[1], fit.kernel.length_scales()[0]);
  // Reported likelihood is the likelihood of the reported parameters.
  Eigen::Vector4d pf;
  pf << fit.kernel.log_parameters(), std::log(fit.noise_variance);
  EXPECT_NEAR(log_marginal_likelihood(model, x, y, pf, nullptr), fit.log_likelihood, 1e-9);
}

TEST(MarginalLikelihood, ProfiledMeanIsTheBestConstantAndKeepsTheGradientExact) {
  Random random(21);
  const Eigen::MatrixXd x = random_points(random, 14, 2);
  Eigen::VectorXd r(14);
  for (int i = 0; i < 14; ++i) r[i] = 3.0 + std::cos(4.0 * x(i, 0)) * x(i, 1);  // far from zero mean
  for (KernelType type : {KernelType::squared_exponential, KernelType::matern52}) {
    const LikelihoodModel plain{type, 2, 1e-10, false};
    const LikelihoodModel profiled{type, 2, 1e-10, true};
    const Eigen::Vector4d p(std::log(0.3), std::log(0.5), std::log(0.8), std::log(1e-3));
    double mean = 0.0;
    const double value = log_marginal_likelihood(profiled, x, r, p, nullptr, &mean);
    // The profiled value is the plain likelihood at r - m, and no other constant does better.
    const Eigen::VectorXd centred = (r.array() - mean).matrix();
    EXPECT_NEAR(value, log_marginal_likelihood(plain, x, centred, p, nullptr), 1e-10);
    for (double shift : {-0.1, -1e-3, 1e-3, 0.1}) {
      const Eigen::VectorXd other = (r.array() - mean - shift).matrix();
      EXPECT_LT(log_marginal_likelihood(plain, x, other, p, nullptr), value) << "shift " << shift;
    }
    // d log p / dm = 0 at the best m, so the plain gradient formula stays exact.
    Eigen::VectorXd gradient;
    log_marginal_likelihood(profiled, x, r, p, &gradient);
    for (Eigen::Index k = 0; k < p.size(); ++k) {
      const double h = 1e-5;
      Eigen::VectorXd plus = p, minus = p;
      plus[k] += h;
      minus[k] -= h;
      const double fd = (log_marginal_likelihood(profiled, x, r, plus, nullptr) -
                         log_marginal_likelihood(profiled, x, r, minus, nullptr)) /
                        (2 * h);
      EXPECT_NEAR(gradient[k], fd, 1e-6 * (1.0 + std::abs(fd))) << to_string(type) << " parameter " << k;
    }
    // The GP computes the same mean (generalised least squares) for the same hyperparameters.
    GaussianProcess gp(2, Kernel(type, Eigen::Vector2d(0.3, 0.5), 0.8), 1e-3, 0.0, 1e-10);
    gp.set_samples(x, r);
    EXPECT_NEAR(gp.generalized_least_squares_mean(), mean, 1e-10);
    // ... which is 1^T A^-1 r / 1^T A^-1 1 computed densely.
    Eigen::MatrixXd a(14, 14);
    gp.kernel().cross_covariance(x, x, a);
    a.diagonal().array() += 1e-3 + gp.jitter();
    const Eigen::VectorXd inverse_ones = a.ldlt().solve(Eigen::VectorXd::Ones(14));
    EXPECT_NEAR(gp.generalized_least_squares_mean(), inverse_ones.dot(r) / inverse_ones.sum(), 1e-10);
  }
}

TEST(MarginalLikelihood, LengthScalePriorPullsTheFitTowardsItsMedian) {
  // The second input is irrelevant: plain maximum likelihood sends its length scale to the
  // upper bound; a tight log-normal prior keeps both near the prior median instead.
  Random random(17);
  const Eigen::MatrixXd x = random_points(random, 12, 2);
  Eigen::VectorXd y(12);
  for (int i = 0; i < 12; ++i) y[i] = std::sin(6.0 * x(i, 0));
  y.array() -= y.mean();
  const Kernel start(KernelType::matern52, Eigen::Vector2d(0.3, 0.3), 1.0);
  LikelihoodFitSettings settings;
  Random fit_random(3);
  const FittedHyperparameters plain = fit_maximum_likelihood(start, 1e-4, x, y, 1e-10, settings, fit_random);
  EXPECT_GT(plain.kernel.length_scales()[1], 5.0);
  settings.length_scale_prior_median = 0.7;
  settings.length_scale_prior_sigma = 0.05;
  const FittedHyperparameters map = fit_maximum_likelihood(start, 1e-4, x, y, 1e-10, settings, fit_random);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(map.kernel.length_scales()[d], 0.7, 0.07) << "dimension " << d;
  // The reported likelihood stays the plain likelihood of the reported parameters.
  const LikelihoodModel model{KernelType::matern52, 2, 1e-10};
  Eigen::Vector4d pm;
  pm << map.kernel.log_parameters(), std::log(map.noise_variance);
  EXPECT_NEAR(log_marginal_likelihood(model, x, y, pm, nullptr), map.log_likelihood, 1e-9);
  EXPECT_LT(map.log_likelihood, plain.log_likelihood);
}
