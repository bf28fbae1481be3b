#pragma once
// Stationary covariance functions of the scaled distance q = sum_d ((a_d - b_d) / l_d)^2:
// squared exponential  k = s2 exp(-q / 2)
// Matern 5/2           k = s2 (1 + sqrt(5q) + 5q/3) exp(-sqrt(5q))
// One length scale means isotropic, one per dimension means ARD (automatic relevance).
// Everything the GP needs is expressed through k(q) and dk/dq, so a kernel is one small table.
#include <Eigen/Core>

#include <string>

namespace wbtune::bo {

enum class KernelType { squared_exponential, matern52 };

std::string to_string(KernelType type);
KernelType kernel_type_from_string(const std::string& name);

class Kernel {
 public:
  // Throws wbtune::Error unless every length scale and the signal variance are finite and > 0.
  Kernel(KernelType type, Eigen::VectorXd length_scales, double signal_variance);

  KernelType type() const { return type_; }
  bool isotropic() const { return length_scales_.size() == 1; }
  const Eigen::VectorXd& length_scales() const { return length_scales_; }
  double signal_variance() const { return signal_variance_; }
  // Throws unless the kernel has one length scale or `dimension` of them.
  void check_dimension(int dimension) const;

  double operator()(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) const;

  // out(i, j) = k(A.row(i), B.row(j)); vectorised over the rows of A.
  void cross_covariance(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                        Eigen::Ref<Eigen::MatrixXd> out) const;

  // k[i] = k(x, B.row(i)) and jacobian(i, d) = d k[i] / d x_d.
  void covariance_and_gradient(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::MatrixXd>& b,
                               Eigen::VectorXd& k, Eigen::MatrixXd& jacobian) const;

  // Hyperparameters in log space: [log l_1 .. log l_m, log s2].
  int parameter_count() const { return static_cast<int>(length_scales_.size()) + 1; }
  Eigen::VectorXd log_parameters() const;
  Kernel with_log_parameters(const Eigen::Ref<const Eigen::VectorXd>& log_parameters) const;

  // d k(a, b) / d log-parameters (same layout as log_parameters()).
  void log_parameter_gradient(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                              Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  double length_scale(Eigen::Index d) const { return isotropic() ? length_scales_[0] : length_scales_[d]; }
  double value_of_q(double q) const;
  double derivative_of_q(double q) const;

  KernelType type_;
  Eigen::VectorXd length_scales_;
  double signal_variance_;
};

}  // namespace wbtune::bo
