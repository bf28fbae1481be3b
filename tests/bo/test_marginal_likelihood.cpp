// Log marginal likelihood: value against the closed form for two points, analytic gradient
// against central finite differences, and the maximum-likelihood fit against its start.
#include "wbtune/bo/gaussian_process.hpp"
#include "wbtune/bo/hyperparameter_policy.hpp"
#include "wbtune/bo/marginal_likelihood.hpp"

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
