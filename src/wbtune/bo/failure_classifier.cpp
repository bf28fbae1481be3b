#include "wbtune/bo/failure_classifier.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace wbtune::bo {
namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;
constexpr double kLog2Pi = 1.83787706640934548356;

// log Phi(z) and the inverse Mills ratio N(z) / Phi(z), accurate where Phi(z) underflows: below
// z = -30 the asymptotic series of the Mills ratio (Abramowitz & Stegun 26.2.12) takes over.
double log_normal_cdf(double z) {
  if (z > -30.0) return std::log(0.5 * std::erfc(-z * kInvSqrt2));
  const double z2 = z * z;
  return -0.5 * z2 - std::log(-z) - 0.5 * kLog2Pi + std::log1p(-1.0 / z2 + 3.0 / (z2 * z2));
}

double mills_ratio(double z) {
  if (z > -30.0) return kInvSqrt2Pi * std::exp(-0.5 * z * z) / (0.5 * std::erfc(-z * kInvSqrt2));
  const double z2 = z * z;
  return -z / (1.0 - 1.0 / z2 + 3.0 / (z2 * z2));
}

constexpr int kMaxNewtonSteps = 100;
constexpr int kMaxHalvings = 20;
constexpr double kTolerance = 1e-10;

}  // namespace

double normal_cdf(double z) { return 0.5 * std::erfc(-z * kInvSqrt2); }

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    std::ostringstream msg;
    msg << "bo: normal quantile of " << p << "; expected a probability strictly between 0 and 1";
    throw Error(msg.str());
  }
  double low = -12.0, high = 12.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (low + high);
    (normal_cdf(mid) < p ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double failure_rate(const std::vector<bool>& failed) {
  double count = 0.0;
  for (bool f : failed) count += f ? 1.0 : 0.0;
  return (count + 0.5) / (static_cast<double>(failed.size()) + 1.0);
}

double prior_mean_for_rate(double rate, double latent_variance) {
  // Far from every trial the latent is N(m, s2), and P(fail) = Phi(m / sqrt(1 + s2)).
  return normal_quantile(rate) * std::sqrt(1.0 + latent_variance);
}

FailureClassifier::FailureClassifier(Kernel kernel, Eigen::MatrixXd inputs, const std::vector<bool>& failed,
                                     double prior_mean)
    : kernel_(std::move(kernel)), inputs_(std::move(inputs)), prior_mean_(prior_mean) {
  const Eigen::Index n = inputs_.rows();
  if (n == 0) throw Error("bo: the failure classifier needs at least one trial");
  if (static_cast<std::size_t>(n) != failed.size()) {
    std::ostringstream msg;
    msg << "bo: the failure classifier has " << n << " inputs and " << failed.size() << " failure flags";
    throw Error(msg.str());
  }
  kernel_.check_dimension(static_cast<int>(inputs_.cols()));
  if (!std::isfinite(prior_mean_)) throw Error("bo: the failure classifier's prior mean is not finite");
  labels_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) labels_[i] = failed[static_cast<std::size_t>(i)] ? 1.0 : -1.0;
  covariance_.resize(n, n);
  kernel_.cross_covariance(inputs_, inputs_, covariance_);
  find_mode();
}

void FailureClassifier::likelihood_derivatives(const Eigen::VectorXd& f, Eigen::VectorXd& gradient, Eigen::VectorXd& w) const {
  gradient.resize(f.size());
  w.resize(f.size());
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double z = labels_[i] * f[i];
    const double r = mills_ratio(z);
    gradient[i] = labels_[i] * r;
    w[i] = r * (z + r);  // -d2/df2 log Phi(y f) >= 0
  }
}

// R&W Algorithm 3.1 on g = f - m (the prior mean moved out), with step halving on the objective
// Psi = log p(y | f) - g' K^-1 g / 2, which is concave (the probit is log-concave): Newton's
// full step only overshoots far from the mode.
void FailureClassifier::find_mode() {
  const Eigen::Index n = inputs_.rows();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n), a = Eigen::VectorXd::Zero(n);
  auto objective = [&](const Eigen::VectorXd& a_, const Eigen::VectorXd& g_) {
    double log_likelihood = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) log_likelihood += log_normal_cdf(labels_[i] * (prior_mean_ + g_[i]));
    return log_likelihood - 0.5 * a_.dot(g_);
  };
  double psi = objective(a, g);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  for (iterations_ = 0; iterations_ < kMaxNewtonSteps; ++iterations_) {
    Eigen::VectorXd gradient, w;
    likelihood_derivatives((g.array() + prior_mean_).matrix(), gradient, w);
    const Eigen::VectorXd s = w.cwiseSqrt();
    const Eigen::LLT<Eigen::MatrixXd> factor(identity + s.asDiagonal() * covariance_ * s.asDiagonal());
    const Eigen::VectorXd b = w.cwiseProduct(g) + gradient;
    Eigen::VectorXd a_new = b - s.cwiseProduct(factor.solve(s.cwiseProduct(covariance_ * b)));
    Eigen::VectorXd g_new = covariance_ * a_new;
    double psi_new = objective(a_new, g_new);
    for (int h = 0; h < kMaxHalvings && psi_new < psi; ++h) {
      a_new = 0.5 * (a + a_new);
      g_new = covariance_ * a_new;
      psi_new = objective(a_new, g_new);
    }
    const bool converged = std::abs(psi_new - psi) < kTolerance * (1.0 + std::abs(psi));
    if (psi_new >= psi) {
      a = a_new;
      g = g_new;
      psi = psi_new;
    }
    if (converged) break;
  }
  mode_ = (g.array() + prior_mean_).matrix();
  Eigen::VectorXd w;
  likelihood_derivatives(mode_, gradient_, w);
  sqrt_w_ = w.cwiseSqrt();
  b_factor_.compute(identity + sqrt_w_.asDiagonal() * covariance_ * sqrt_w_.asDiagonal());
  const Eigen::MatrixXd l = b_factor_.matrixL();
  log_marginal_likelihood_ = psi - l.diagonal().array().log().sum();
}

void FailureClassifier::predict_latent(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::Ref<Eigen::VectorXd> mean,
                                       Eigen::Ref<Eigen::VectorXd> variance) const {
  if (points.cols() != inputs_.cols()) {
    std::ostringstream msg;
    msg << "bo: failure prediction points have " << points.cols() << " columns; expected " << inputs_.cols();
    throw Error(msg.str());
  }
  // In blocks of rows that stay in cache, as GaussianProcess::predict: rows of
  // k(x*, X) W^1/2 (L^T)^-1, whose squared norms are what the prior variance loses.
  constexpr Eigen::Index kBlock = 256;
  const Eigen::Index m = points.rows(), n = inputs_.rows();
  Eigen::MatrixXd cross(std::min(kBlock, m), n);
  for (Eigen::Index start = 0; start < m; start += kBlock) {
    const Eigen::Index rows = std::min(kBlock, m - start);
    auto block = cross.topRows(rows);
    kernel_.cross_covariance(points.middleRows(start, rows), inputs_, block);
    mean.segment(start, rows) = ((block * gradient_).array() + prior_mean_).matrix();
    block = block * sqrt_w_.asDiagonal();
    b_factor_.matrixU().solveInPlace<Eigen::OnTheRight>(block);
    variance.segment(start, rows) = (kernel_.signal_variance() - block.rowwise().squaredNorm().array()).cwiseMax(0.0).matrix();
  }
}

Eigen::VectorXd FailureClassifier::failure_probability(const Eigen::Ref<const Eigen::MatrixXd>& points) const {
  Eigen::VectorXd mean(points.rows()), variance(points.rows());
  predict_latent(points, mean, variance);
  Eigen::VectorXd p(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) p[i] = normal_cdf(mean[i] / std::sqrt(1.0 + variance[i]));
  return p;
}

FailureClassifier fit_failure_classifier(const Eigen::MatrixXd& inputs, const std::vector<bool>& failed, KernelType type,
                                         const std::vector<Eigen::VectorXd>& length_scale_candidates,
                                         double latent_variance) {
  if (length_scale_candidates.empty()) throw Error("bo: the failure classifier has no candidate length scales");
  const double mean = prior_mean_for_rate(failure_rate(failed), latent_variance);
  std::optional<FailureClassifier> best;
  for (const Eigen::VectorXd& scales : length_scale_candidates) {
    FailureClassifier candidate(Kernel(type, scales, latent_variance), inputs, failed, mean);
    if (!best || candidate.log_marginal_likelihood() > best->log_marginal_likelihood()) best.emplace(std::move(candidate));
  }
  return std::move(*best);
}

}  // namespace wbtune::bo
