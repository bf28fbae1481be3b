#pragma once
// The probability that a trial fails (falls, fails its QP, diverges), learned from the trials'
// outcomes by Gaussian-process classification beside the cost GP:
//   a latent f ~ GP(m, k), P(fail | f) = Phi(f) (the probit likelihood),
//   the posterior over f approximated by Laplace's method (its mode by Newton's method, the
//   curvature there; Rasmussen & Williams, "Gaussian Processes for Machine Learning", 2006,
//   section 3.4, Algorithms 3.1 and 3.2),
//   the predictive probability Phi(mean / sqrt(1 + variance)) of the latent's Gaussian
//   (exact for the probit link, R&W eq. 3.82).
// Written here because no Debian package offers GP classification in C++ (Eigen, NLopt and the
// packaged GP code have none); tests/bo/test_failure_classifier.cpp checks the mode against its
// fixed-point equation, the predictive probability against numerical integration of the
// Laplace posterior, and the calibration on held-out trials.
//
// The prior mean m is the probit of the smoothed failure rate (n_failed + 1/2) / (n + 1), scaled
// so that far from every trial the prediction is that rate: an unexplored point is as risky as
// the trials so far say an average one is, which keeps exploration near safe trials while
// failures are common and lets it go everywhere once they are rare. The kernel is chosen
// among candidate length scales by the Laplace approximation of the marginal likelihood.
#include "wbtune/bo/kernel.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace wbtune::bo {

// The standard normal distribution function Phi(z), and its inverse (bisection; |z| <= 12).
double normal_cdf(double z);
double normal_quantile(double p);

class FailureClassifier {
 public:
  // `inputs`: one unit-cube point per row; `failed`: one flag per row. The kernel's signal
  // variance is the latent's prior variance. Throws wbtune::Error for sizes that disagree, no
  // inputs, or a kernel of another dimension.
  FailureClassifier(Kernel kernel, Eigen::MatrixXd inputs, const std::vector<bool>& failed, double prior_mean);

  const Kernel& kernel() const { return kernel_; }
  double prior_mean() const { return prior_mean_; }
  const Eigen::VectorXd& latent_mode() const { return mode_; }  // the posterior mode of f at the inputs
  int newton_iterations() const { return iterations_; }
  // log q(y | X): the Laplace approximation of the marginal likelihood (R&W eq. 3.32).
  double log_marginal_likelihood() const { return log_marginal_likelihood_; }

  // The latent's approximate posterior at the rows of `points` (unit cube).
  void predict_latent(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::Ref<Eigen::VectorXd> mean,
                      Eigen::Ref<Eigen::VectorXd> variance) const;
  // P(fail) at the rows of `points`.
  Eigen::VectorXd failure_probability(const Eigen::Ref<const Eigen::MatrixXd>& points) const;

 private:
  void find_mode();
  // d log p(y | f) / d f and W = -d2 log p(y | f) / d f2 (diagonal) at latent values f.
  void likelihood_derivatives(const Eigen::VectorXd& f, Eigen::VectorXd& gradient, Eigen::VectorXd& w) const;

  Kernel kernel_;
  Eigen::MatrixXd inputs_;
  Eigen::VectorXd labels_;  // +1 failed, -1 not
  double prior_mean_;
  Eigen::MatrixXd covariance_;
  Eigen::VectorXd mode_;
  Eigen::VectorXd gradient_;  // d log p(y | f) / d f at the mode
  Eigen::VectorXd sqrt_w_;    // sqrt of the negative Hessian of log p(y | f) at the mode
  Eigen::LLT<Eigen::MatrixXd> b_factor_;  // I + W^1/2 K W^1/2
  int iterations_ = 0;
  double log_marginal_likelihood_ = 0.0;
};

// The smoothed failure rate (n_failed + 1/2) / (n + 1) and the prior mean that predicts it far
// from every trial for a latent of prior variance `latent_variance`.
double failure_rate(const std::vector<bool>& failed);
double prior_mean_for_rate(double rate, double latent_variance);

// The classifier for these trials: prior mean from failure_rate, and the kernel of `type` with
// the candidate length scales (each one shared scale or one per dimension) whose Laplace
// marginal likelihood is highest. Throws wbtune::Error for an empty candidate list.
FailureClassifier fit_failure_classifier(const Eigen::MatrixXd& inputs, const std::vector<bool>& failed, KernelType type,
                                         const std::vector<Eigen::VectorXd>& length_scale_candidates,
                                         double latent_variance);

}  // namespace wbtune::bo
