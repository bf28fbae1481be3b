// The failure classifier (failure_classifier.hpp): the Laplace mode against its fixed-point
// equation and a hand-solved one-trial case, the predictive probability against numerical
// integration over the latent posterior, the prior mean against the smoothed failure rate, and
// the calibration on held-out trials (a reliability table).
#include "wbtune/bo/failure_classifier.hpp"
#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace wbtune::bo;

namespace {

double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * 3.14159265358979323846); }

// A 2-D set of trials whose failures lie beyond a diagonal.
struct Trials {
  Eigen::MatrixXd inputs;
  std::vector<bool> failed;
};

double true_failure_probability(const Eigen::VectorXd& x) { return normal_cdf(6.0 * (x[0] + 0.5 * x[1] - 0.8)); }

Trials drawn_trials(int count, Random& random) {
  Trials t;
  t.inputs.resize(count, 2);
  for (int i = 0; i < count; ++i) {
    t.inputs.row(i) << random.uniform(), random.uniform();
    t.failed.push_back(random.uniform() < true_failure_probability(t.inputs.row(i).transpose()));
  }
  return t;
}

}  // namespace

TEST(FailureClassifier, ModeSolvesTheLaplaceFixedPointEquation) {
  Random random(5);
  const Trials t = drawn_trials(25, random);
  const Kernel kernel(KernelType::matern52, Eigen::Vector2d(0.3, 0.4), 4.0);
  const FailureClassifier c(kernel, t.inputs, t.failed, -0.7);
  // R&W eq. 3.17: f - m = K grad log p(y | f) at the mode.
  Eigen::MatrixXd k(25, 25);
  kernel.cross_covariance(t.inputs, t.inputs, k);
  Eigen::VectorXd gradient(25);
  for (int i = 0; i < 25; ++i) {
    const double y = t.failed[static_cast<std::size_t>(i)] ? 1.0 : -1.0;
    const double z = y * c.latent_mode()[i];
    gradient[i] = y * normal_pdf(z) / normal_cdf(z);
  }
  const Eigen::VectorXd residual = (c.latent_mode().array() - c.prior_mean()).matrix() - k * gradient;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT(c.newton_iterations(), 30);
}

TEST(FailureClassifier, OneTrialMatchesTheHandSolvedMode) {
  // One failed trial, prior N(m, s2): the mode solves g = s2 N(m + g) / Phi(m + g) (solved by
  // bisection here), its latent variance is s2 / (1 + W s2), and the Laplace evidence is
  // log Phi(f) - g^2 / (2 s2) - log(1 + W s2) / 2.
  const double s2 = 4.0, m = -0.5;
  double low = 0.0, high = 20.0;
  for (int i = 0; i < 200; ++i) {
    const double g = 0.5 * (low + high);
    const double f = m + g;
    (g < s2 * normal_pdf(f) / normal_cdf(f) ? low : high) = g;
  }
  const double g = 0.5 * (low + high), f = m + g;
  const double r = normal_pdf(f) / normal_cdf(f);
  const double w = r * (f + r);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(1, 3, 0.4);
  const FailureClassifier c(Kernel(KernelType::squared_exponential, Eigen::VectorXd::Constant(1, 0.2), s2), x, {true}, m);
  EXPECT_NEAR(c.latent_mode()[0], f, 1e-9);
  Eigen::VectorXd mean(1), variance(1);
  c.predict_latent(x, mean, variance);
  EXPECT_NEAR(mean[0], f, 1e-9);
  EXPECT_NEAR(variance[0], s2 / (1.0 + w * s2), 1e-9);
  EXPECT_NEAR(c.log_marginal_likelihood(), std::log(normal_cdf(f)) - g * g / (2.0 * s2) - 0.5 * std::log(1.0 + w * s2), 1e-9);
}

TEST(FailureClassifier, PredictiveProbabilityIsTheIntegralOverTheLatentPosterior) {
  Random random(8);
  const Trials t = drawn_trials(20, random);
  const FailureClassifier c(Kernel(KernelType::matern52, Eigen::VectorXd::Constant(1, 0.3), 4.0), t.inputs, t.failed, 0.2);
  Eigen::MatrixXd points(4, 2);
  points << 0.1, 0.1, 0.5, 0.5, 0.9, 0.2, 30.0, 30.0;  // the last far from every trial
  Eigen::VectorXd mean(4), variance(4);
  c.predict_latent(points, mean, variance);
  const Eigen::VectorXd p = c.failure_probability(points);
  for (int i = 0; i < 4; ++i) {
    // Integral of Phi(f) N(f; mean, variance) df, trapezoid rule over +-12 sd.
    const double sd = std::sqrt(variance[i]);
    const int steps = 20000;
    double integral = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const double u = -12.0 + 24.0 * k / steps;
      const double weight = (k == 0 || k == steps) ? 0.5 : 1.0;
      integral += weight * normal_cdf(mean[i] + sd * u) * normal_pdf(u) * 24.0 / steps;
    }
    EXPECT_NEAR(p[i], integral, 1e-7) << "point " << i;
  }
  // Far from the trials: the prior, Phi(m / sqrt(1 + s2)).
  EXPECT_NEAR(p[3], normal_cdf(0.2 / std::sqrt(5.0)), 1e-9);
}

TEST(FailureClassifier, FarFromEveryTrialItPredictsTheSmoothedFailureRate) {
  const std::vector<bool> failed{false, false, true, false, false, false, false};
  EXPECT_DOUBLE_EQ(failure_rate(failed), 1.5 / 8.0);
  EXPECT_NEAR(normal_cdf(normal_quantile(0.0123)), 0.0123, 1e-12);
  Eigen::MatrixXd x(7, 1);
  x << 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  const FailureClassifier c = fit_failure_classifier(x, failed, KernelType::matern52,
                                                     {Eigen::VectorXd::Constant(1, 0.05), Eigen::VectorXd::Constant(1, 0.2)}, 4.0);
  const Eigen::VectorXd far = c.failure_probability(Eigen::MatrixXd::Constant(1, 1, 40.0));
  EXPECT_NEAR(far[0], 1.5 / 8.0, 1e-9);
  // Beside the one failure the risk is higher than far away, beside the safe trials lower.
  Eigen::MatrixXd near(2, 1);
  near << 0.2, 0.55;
  const Eigen::VectorXd p = c.failure_probability(near);
  EXPECT_GT(p[0], 1.5 / 8.0);
  EXPECT_LT(p[1], 1.5 / 8.0);
}

TEST(FailureClassifier, IsCalibratedOnHeldOutTrials) {
  // Reliability table: 60 trials to learn from, 4000 held out, five bins of predicted risk.
  Random random(21);
  const Trials train = drawn_trials(60, random);
  const Trials test = drawn_trials(4000, random);
  std::vector<Eigen::VectorXd> scales;
  for (double l : {0.1, 0.2, 0.4, 0.8}) scales.push_back(Eigen::VectorXd::Constant(1, l));
  const FailureClassifier c = fit_failure_classifier(train.inputs, train.failed, KernelType::matern52, scales, 4.0);
  const Eigen::VectorXd p = c.failure_probability(test.inputs);
  std::vector<double> predicted(5, 0.0), observed(5, 0.0), count(5, 0.0);
  double brier = 0.0, brier_constant = 0.0;
  const double rate = failure_rate(train.failed);
  for (int i = 0; i < 4000; ++i) {
    const double y = test.failed[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
    const auto bin = static_cast<std::size_t>(std::min(4.0, std::floor(p[i] * 5.0)));
    predicted[bin] += p[i];
    observed[bin] += y;
    count[bin] += 1.0;
    brier += (p[i] - y) * (p[i] - y) / 4000.0;
    brier_constant += (rate - y) * (rate - y) / 4000.0;
  }
  for (std::size_t b = 0; b < 5; ++b) {
    if (count[b] < 100) continue;
    EXPECT_NEAR(observed[b] / count[b], predicted[b] / count[b], 0.12)
        << "bin " << b << ": " << count[b] << " trials, predicted " << predicted[b] / count[b] << ", observed "
        << observed[b] / count[b];
  }
  // The labels are random: the true probabilities' own Brier score is the floor.
  double brier_truth = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double y = test.failed[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
    const double q = true_failure_probability(test.inputs.row(i).transpose());
    brier_truth += (q - y) * (q - y) / 4000.0;
  }
  EXPECT_LT(brier, 0.5 * brier_constant);
  EXPECT_LT(brier, brier_truth + 0.03);
}

TEST(FailureClassifier, RefusesInconsistentInput) {
  const Kernel kernel(KernelType::matern52, Eigen::VectorXd::Constant(1, 0.3), 4.0);
  EXPECT_THROW(FailureClassifier(kernel, Eigen::MatrixXd(0, 2), {}, 0.0), wbtune::Error);
  EXPECT_THROW(FailureClassifier(kernel, Eigen::MatrixXd::Zero(2, 2), {true}, 0.0), wbtune::Error);
  EXPECT_THROW(normal_quantile(1.0), wbtune::Error);
  EXPECT_THROW(fit_failure_classifier(Eigen::MatrixXd::Zero(1, 2), {true}, KernelType::matern52, {}, 4.0), wbtune::Error);
}
