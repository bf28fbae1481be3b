#include "wbtune/bo/marginal_likelihood.hpp"

#include "wbtune/common/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <numbers>

namespace wbtune::bo {

double log_marginal_likelihood(const LikelihoodModel& model, const Eigen::MatrixXd& inputs,
                               const Eigen::VectorXd& residual, const Eigen::VectorXd& log_parameters,
                               Eigen::VectorXd* gradient, double* fitted_mean) {
  const int m = model.length_scale_count;
  if (log_parameters.size() != m + 2) throw Error("bo: likelihood parameter vector has the wrong size");
  const Eigen::Index n = inputs.rows();
  const Kernel kernel(model.kernel_type, log_parameters.head(m).array().exp().matrix(), std::exp(log_parameters[m]));
  const double noise = std::exp(log_parameters[m + 1]);
  if (gradient) gradient->setZero(m + 2);
  if (fitted_mean) *fitted_mean = 0.0;
  if (n == 0) return 0.0;

  Eigen::MatrixXd k(n, n);
  kernel.cross_covariance(inputs, inputs, k);
  Eigen::LLT<Eigen::MatrixXd> llt;
  double jitter = model.base_jitter * kernel.signal_variance();
  double jitter_factor = 1.0;
  for (int attempt = 0;; ++attempt) {
    Eigen::MatrixXd a = k;
    a.diagonal().array() += noise + jitter * jitter_factor;
    llt.compute(a);
    if (llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > 0.0) break;
    if (attempt >= 8) return -std::numeric_limits<double>::infinity();
    jitter_factor *= 10.0;
  }
  jitter *= jitter_factor;
  Eigen::VectorXd centred = residual;
  if (model.profile_mean) {
    const Eigen::VectorXd inverse_ones = llt.solve(Eigen::VectorXd::Ones(n));
    const double mean = inverse_ones.dot(residual) / inverse_ones.sum();
    centred.array() -= mean;
    if (fitted_mean) *fitted_mean = mean;
  }
  const Eigen::VectorXd alpha = llt.solve(centred);
  const double log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  const double value =
      -0.5 * centred.dot(alpha) - 0.5 * log_det - 0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
  if (!gradient) return value;

  // W = alpha alpha^T - A^-1; each gradient entry is 1/2 sum_ij W_ij dA_ij/dtheta.
  Eigen::MatrixXd w = -llt.solve(Eigen::MatrixXd::Identity(n, n));
  w.noalias() += alpha * alpha.transpose();
  Eigen::VectorXd pair_gradient(m + 1);
  Eigen::VectorXd& g = *gradient;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {  // off-diagonal pairs count twice, times 1/2
      kernel.log_parameter_gradient(inputs.row(i), inputs.row(j), pair_gradient);
      g.head(m + 1) += w(i, j) * pair_gradient;
    }
  }
  // Diagonal: dk_ii/dlog l = 0, dk_ii/dlog s2 = s2; the jitter scales with s2 as well.
  const double trace_w = w.trace();
  g[m] += 0.5 * (kernel.signal_variance() + jitter) * trace_w;
  g[m + 1] = 0.5 * noise * trace_w;
  return value;
}

}  // namespace wbtune::bo
