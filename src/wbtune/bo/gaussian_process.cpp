#include "wbtune/bo/gaussian_process.hpp"

#include "wbtune/common/error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace wbtune::bo {
namespace {
constexpr double kMaxJitterMultiplier = 1e8;
}

GaussianProcess::GaussianProcess(int dimension, Kernel kernel, double noise_variance, double mean, double base_jitter)
    : dimension_(dimension), kernel_(std::move(kernel)), noise_variance_(noise_variance), mean_(mean),
      base_jitter_(base_jitter), inputs_(0, dimension) {
  if (dimension < 1) throw Error("bo: GP dimension must be at least 1");
  kernel_.check_dimension(dimension);
  if (!std::isfinite(noise_variance) || noise_variance < 0.0) {
    std::ostringstream msg;
    msg << "bo: GP noise variance is " << noise_variance << "; expected a finite value >= 0";
    throw Error(msg.str());
  }
  if (!std::isfinite(mean)) throw Error("bo: GP prior mean must be finite");
  if (!std::isfinite(base_jitter) || base_jitter < 0.0 || base_jitter > 1e-2) {
    std::ostringstream msg;
    msg << "bo: GP jitter is " << base_jitter << "; expected a value in [0, 1e-2]";
    throw Error(msg.str());
  }
}

void GaussianProcess::check_point(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != dimension_) {
    std::ostringstream msg;
    msg << "bo: GP point has " << x.size() << " entries; expected " << dimension_;
    throw Error(msg.str());
  }
  if (!x.allFinite()) throw Error("bo: GP point has a non-finite entry");
}

bool GaussianProcess::try_append_row(Eigen::Index row) {
  Eigen::VectorXd off_diagonal(row);
  for (Eigen::Index j = 0; j < row; ++j) off_diagonal[j] = kernel_(inputs_.row(row), inputs_.row(j));
  const double shift = noise_variance_ + jitter();
  const double diagonal = kernel_(inputs_.row(row), inputs_.row(row)) + shift;
  // In exact arithmetic the new pivot^2 is at least the diagonal shift; less than half of it
  // means rounding has destroyed positive definiteness.
  const double min_pivot_squared = std::max(0.5 * shift, 1e-300);
  return cholesky_.append(off_diagonal, diagonal, min_pivot_squared);
}

void GaussianProcess::refactorize() {
  jitter_multiplier_ = 1.0;
  while (true) {
    cholesky_.clear();
    bool ok = true;
    for (Eigen::Index i = 0; i < inputs_.rows() && ok; ++i) ok = try_append_row(i);
    if (ok) break;
    if (base_jitter_ == 0.0) base_jitter_ = 1e-12;  // a zero jitter cannot be escalated
    jitter_multiplier_ *= 10.0;
    if (jitter_multiplier_ > kMaxJitterMultiplier)
      throw Error("bo: GP covariance matrix is not positive definite even with a jitter of 1e-2 x signal variance");
  }
  update_weights();
}

void GaussianProcess::update_weights() {
  alpha_ = (targets_.array() - mean_).matrix();
  cholesky_.solve_lower_in_place(alpha_);
  cholesky_.solve_upper_in_place(alpha_);
}

void GaussianProcess::add_sample(const Eigen::Ref<const Eigen::VectorXd>& x, double y) {
  check_point(x);
  if (!std::isfinite(y)) throw Error("bo: GP target value is not finite");
  const Eigen::Index n = inputs_.rows();
  inputs_.conservativeResize(n + 1, Eigen::NoChange);
  inputs_.row(n) = x.transpose();
  targets_.conservativeResize(n + 1);
  targets_[n] = y;
  if (try_append_row(n))
    update_weights();
  else
    refactorize();  // escalates the jitter
}

void GaussianProcess::set_samples(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets) {
  if (inputs.cols() != dimension_ || inputs.rows() != targets.size())
    throw Error("bo: GP samples need an n x dimension input matrix and n targets");
  if (!inputs.allFinite() || !targets.allFinite()) throw Error("bo: GP samples contain a non-finite value");
  inputs_ = inputs;
  targets_ = targets;
  refactorize();
}

void GaussianProcess::set_targets(const Eigen::VectorXd& targets, double mean) {
  if (targets.size() != inputs_.rows()) throw Error("bo: GP targets must match the number of samples");
  if (!targets.allFinite() || !std::isfinite(mean)) throw Error("bo: GP targets or mean are not finite");
  targets_ = targets;
  mean_ = mean;
  update_weights();
}

void GaussianProcess::set_hyperparameters(Kernel kernel, double noise_variance) {
  kernel.check_dimension(dimension_);
  if (!std::isfinite(noise_variance) || noise_variance < 0.0) throw Error("bo: GP noise variance must be finite and >= 0");
  kernel_ = std::move(kernel);
  noise_variance_ = noise_variance;
  refactorize();
}

void GaussianProcess::predict(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::Ref<Eigen::VectorXd> mean,
                              Eigen::Ref<Eigen::VectorXd> variance) const {
  if (points.cols() != dimension_) throw Error("bo: GP prediction points have the wrong number of columns");
  const Eigen::Index m = points.rows();
  const Eigen::Index n = inputs_.rows();
  const double prior = kernel_.signal_variance();
  if (n == 0) {
    mean.setConstant(mean_);
    variance.setConstant(prior);
    return;
  }
  Eigen::MatrixXd cross(std::min(chunk_rows, m), n);
  for (Eigen::Index start = 0; start < m; start += chunk_rows) {
    const Eigen::Index rows = std::min(chunk_rows, m - start);
    auto block = cross.topRows(rows);
    kernel_.cross_covariance(points.middleRows(start, rows), inputs_, block);
    mean.segment(start, rows).noalias() = block * alpha_;
    mean.segment(start, rows).array() += mean_;
    cholesky_.solve_rows_in_place(block);  // rows of K_* L^-T (measured faster than L^-1 K_*^T)
    variance.segment(start, rows) = (prior - block.array().square().rowwise().sum()).max(0.0).matrix();
  }
}

void GaussianProcess::predict_with_gradient(const Eigen::Ref<const Eigen::VectorXd>& x, double& mean, double& variance,
                                            Eigen::VectorXd& mean_gradient, Eigen::VectorXd& variance_gradient) const {
  check_point(x);
  const double prior = kernel_.signal_variance();
  if (inputs_.rows() == 0) {
    mean = mean_;
    variance = prior;
    mean_gradient = Eigen::VectorXd::Zero(dimension_);
    variance_gradient = Eigen::VectorXd::Zero(dimension_);
    return;
  }
  Eigen::VectorXd k;
  Eigen::MatrixXd jacobian;
  kernel_.covariance_and_gradient(x, inputs_, k, jacobian);
  mean = mean_ + k.dot(alpha_);
  mean_gradient = jacobian.transpose() * alpha_;
  Eigen::VectorXd v = k;
  cholesky_.solve_lower_in_place(v);
  variance = std::max(0.0, prior - v.squaredNorm());
  cholesky_.solve_upper_in_place(v);  // now K^-1 k
  variance_gradient = -2.0 * (jacobian.transpose() * v);
}

double GaussianProcess::generalized_least_squares_mean() const {
  if (inputs_.rows() == 0) return 0.0;
  // With A = L L^T: 1^T A^-1 y = (L^-1 1) . (L^-1 y) and 1^T A^-1 1 = |L^-1 1|^2 > 0.
  Eigen::VectorXd ones = Eigen::VectorXd::Ones(inputs_.rows());
  Eigen::VectorXd targets = targets_;
  cholesky_.solve_lower_in_place(ones);
  cholesky_.solve_lower_in_place(targets);
  return ones.dot(targets) / ones.squaredNorm();
}

double GaussianProcess::log_marginal_likelihood() const {
  const Eigen::Index n = inputs_.rows();
  const Eigen::VectorXd residual = (targets_.array() - mean_).matrix();
  return -0.5 * residual.dot(alpha_) - 0.5 * cholesky_.log_determinant() -
         0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
}

}  // namespace wbtune::bo
