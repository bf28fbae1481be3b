#pragma once
// Log marginal likelihood of GP hyperparameters and its analytic gradient,
//   log p = -1/2 r^T A^-1 r - 1/2 log det A - n/2 log 2 pi,   A = K + (noise + jitter) I,
//   d log p / d theta = 1/2 tr((alpha alpha^T - A^-1) dA/dtheta),  alpha = A^-1 r,
// with theta = [log l_1 .. log l_m, log signal variance, log noise variance]. The jitter is
// proportional to the signal variance (as in GaussianProcess), so it enters that derivative.
// With profile_mean, a constant prior mean is fitted too: for each theta it takes its
// closed-form best value m = 1^T A^-1 r / 1^T A^-1 1 (generalised least squares), and r - m
// replaces r. The gradient formula is unchanged, since d log p / dm = 0 at that m.
#include "wbtune/bo/kernel.hpp"

#include <Eigen/Core>

namespace wbtune::bo {

struct LikelihoodModel {
  KernelType kernel_type = KernelType::squared_exponential;
  int length_scale_count = 1;  // 1 = isotropic, else the dimension (ARD)
  double base_jitter = 1e-10;  // relative to the signal variance
  bool profile_mean = false;   // fit a constant mean on top of the residual (see above)
};

// Parameter vector size for this model: length scales + signal variance + noise.
inline int likelihood_parameter_count(const LikelihoodModel& model) { return model.length_scale_count + 2; }

// `residual` = targets minus prior mean. Writes the gradient if `gradient` is not null.
// Returns -infinity when A is not positive definite even after escalating the jitter.
// With model.profile_mean, writes the fitted mean to `fitted_mean` if that is not null.
double log_marginal_likelihood(const LikelihoodModel& model, const Eigen::MatrixXd& inputs,
                               const Eigen::VectorXd& residual, const Eigen::VectorXd& log_parameters,
                               Eigen::VectorXd* gradient, double* fitted_mean = nullptr);

}  // namespace wbtune::bo
