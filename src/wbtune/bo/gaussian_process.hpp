#pragma once
// Gaussian-process regression in the unit cube with a constant prior mean (zero included).
// Adding a sample extends the Cholesky factor by one row (O(n^2)); K is never inverted.
// A small diagonal jitter (relative to the signal variance) guards the noise-free case and
// is raised tenfold, with a fresh factorisation, whenever a pivot comes out non-positive.
// Predictions for many points are processed in chunks, so memory stays O(chunk * n).
#include "wbtune/bo/incremental_cholesky.hpp"
#include "wbtune/bo/kernel.hpp"

#include <Eigen/Core>

namespace wbtune::bo {

class GaussianProcess {
 public:
  static constexpr Eigen::Index chunk_rows = 1024;

  // Throws wbtune::Error for a kernel that does not match `dimension`, a negative or
  // non-finite noise variance or mean, or a base jitter outside [0, 1e-2].
  GaussianProcess(int dimension, Kernel kernel, double noise_variance = 0.0, double mean = 0.0,
                  double base_jitter = 1e-10);

  int dimension() const { return dimension_; }
  Eigen::Index sample_count() const { return inputs_.rows(); }
  const Kernel& kernel() const { return kernel_; }
  double noise_variance() const { return noise_variance_; }
  double mean() const { return mean_; }
  double prior_variance() const { return kernel_.signal_variance(); }
  // Diagonal jitter currently in use (absolute), and the base it was escalated from.
  double jitter() const { return base_jitter_ * jitter_multiplier_ * kernel_.signal_variance(); }
  double base_jitter() const { return base_jitter_; }
  const Eigen::MatrixXd& inputs() const { return inputs_; }  // n x d, one sample per row
  const Eigen::VectorXd& targets() const { return targets_; }
  const IncrementalCholesky& cholesky() const { return cholesky_; }
  const Eigen::VectorXd& weights() const { return alpha_; }  // alpha = K^-1 (y - mean)

  // O(n^2): rank-1 extension of the factor. Throws for a wrong size or non-finite values.
  void add_sample(const Eigen::Ref<const Eigen::VectorXd>& x, double y);
  // O(n^3): replaces all samples.
  void set_samples(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets);
  // O(n^2): new targets and mean for the same inputs (e.g. after re-standardising outputs).
  void set_targets(const Eigen::VectorXd& targets, double mean);
  // O(n^3): new kernel and noise, refactorises.
  void set_hyperparameters(Kernel kernel, double noise_variance);

  // Posterior mean and latent variance (without observation noise) at every row of `points`.
  void predict(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::Ref<Eigen::VectorXd> mean,
               Eigen::Ref<Eigen::VectorXd> variance) const;
  // The same for one point, plus d mean / dx and d variance / dx.
  void predict_with_gradient(const Eigen::Ref<const Eigen::VectorXd>& x, double& mean, double& variance,
                             Eigen::VectorXd& mean_gradient, Eigen::VectorXd& variance_gradient) const;

  // O(n^2): the constant prior mean that maximises the likelihood of the current targets,
  // 1^T A^-1 y / 1^T A^-1 1 (generalised least squares); 0 without samples.
  double generalized_least_squares_mean() const;

  // log p(y | X, hyperparameters) of the current samples.
  double log_marginal_likelihood() const;

 private:
  void refactorize();
  bool try_append_row(Eigen::Index row);
  void update_weights();
  void check_point(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  int dimension_;
  Kernel kernel_;
  double noise_variance_;
  double mean_;
  double base_jitter_;
  double jitter_multiplier_ = 1.0;
  Eigen::MatrixXd inputs_;
  Eigen::VectorXd targets_;
  IncrementalCholesky cholesky_;
  Eigen::VectorXd alpha_;
};

}  // namespace wbtune::bo
