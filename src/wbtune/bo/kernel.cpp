#include "wbtune/bo/kernel.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <cmath>
#include <sstream>

namespace wbtune::bo {

namespace {
const EnumNames<KernelType>& kernel_type_names() {
  static const EnumNames<KernelType> names{{KernelType::squared_exponential, "squared_exponential"},
                                           {KernelType::matern52, "matern52"}};
  return names;
}
}  // namespace

std::string to_string(KernelType value) { return kernel_type_names().name(value); }

KernelType kernel_type_from_string(const std::string& name) { return kernel_type_names().parse(name, "bo: kernel"); }

Kernel::Kernel(KernelType type, Eigen::VectorXd length_scales, double signal_variance)
    : type_(type), length_scales_(std::move(length_scales)), signal_variance_(signal_variance) {
  if (length_scales_.size() == 0) throw Error("bo: kernel needs at least one length scale");
  for (Eigen::Index i = 0; i < length_scales_.size(); ++i) {
    if (!std::isfinite(length_scales_[i]) || !(length_scales_[i] > 0.0)) {
      std::ostringstream msg;
      msg << "bo: kernel length scale " << i << " is " << length_scales_[i] << "; expected a finite value > 0";
      throw Error(msg.str());
    }
  }
  if (!std::isfinite(signal_variance_) || !(signal_variance_ > 0.0)) {
    std::ostringstream msg;
    msg << "bo: kernel signal variance is " << signal_variance_ << "; expected a finite value > 0";
    throw Error(msg.str());
  }
}

void Kernel::check_dimension(int dimension) const {
  if (!isotropic() && length_scales_.size() != dimension) {
    std::ostringstream msg;
    msg << "bo: kernel has " << length_scales_.size() << " length scales for a " << dimension
        << "-dimensional space; expected 1 (isotropic) or " << dimension << " (ARD)";
    throw Error(msg.str());
  }
}

double Kernel::value_of_q(double q) const {
  if (type_ == KernelType::squared_exponential) return signal_variance_ * std::exp(-0.5 * q);
  const double r = std::sqrt(5.0 * q);
  return signal_variance_ * (1.0 + r + r * r / 3.0) * std::exp(-r);
}

// dk/dq; finite at q = 0 for both kernels, which keeps gradients at the samples well defined.
double Kernel::derivative_of_q(double q) const {
  if (type_ == KernelType::squared_exponential) return -0.5 * signal_variance_ * std::exp(-0.5 * q);
  const double r = std::sqrt(5.0 * q);
  return -signal_variance_ * (5.0 / 6.0) * (1.0 + r) * std::exp(-r);
}

double Kernel::operator()(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) const {
  double q = 0.0;
  for (Eigen::Index d = 0; d < a.size(); ++d) {
    const double t = (a[d] - b[d]) / length_scale(d);
    q += t * t;
  }
  return value_of_q(q);
}

void Kernel::cross_covariance(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                              Eigen::Ref<Eigen::MatrixXd> out) const {
  const Eigen::Index m = a.rows();
  const Eigen::Index n = b.rows();
  const Eigen::Index dim = a.cols();
  Eigen::MatrixXd a_scaled(m, dim);
  Eigen::MatrixXd b_scaled(n, dim);
  for (Eigen::Index d = 0; d < dim; ++d) {
    a_scaled.col(d) = a.col(d) / length_scale(d);
    b_scaled.col(d) = b.col(d) / length_scale(d);
  }
  // Accumulate q column by column: contiguous, vectorised, and no |a|^2 + |b|^2 - 2ab
  // cancellation (which would make the variance at a sample slightly wrong).
  for (Eigen::Index j = 0; j < n; ++j) {
    auto q = out.col(j).array();
    q.setZero();
    for (Eigen::Index d = 0; d < dim; ++d) q += (a_scaled.col(d).array() - b_scaled(j, d)).square();
  }
  auto k = out.array();
  if (type_ == KernelType::squared_exponential) {
    k = signal_variance_ * (-0.5 * k).exp();
  } else {
    k = (5.0 * k).sqrt();
    k = signal_variance_ * (1.0 + k + k.square() / 3.0) * (-k).exp();
  }
}

void Kernel::covariance_and_gradient(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::MatrixXd>& b,
                                     Eigen::VectorXd& k, Eigen::MatrixXd& jacobian) const {
  const Eigen::Index n = b.rows();
  const Eigen::Index dim = b.cols();
  k.resize(n);
  jacobian.resize(n, dim);
  for (Eigen::Index i = 0; i < n; ++i) {
    double q = 0.0;
    for (Eigen::Index d = 0; d < dim; ++d) {
      const double t = (x[d] - b(i, d)) / length_scale(d);
      q += t * t;
    }
    k[i] = value_of_q(q);
    const double dk_dq = derivative_of_q(q);
    for (Eigen::Index d = 0; d < dim; ++d) {
      const double l = length_scale(d);
      jacobian(i, d) = dk_dq * 2.0 * (x[d] - b(i, d)) / (l * l);
    }
  }
}

Eigen::VectorXd Kernel::log_parameters() const {
  Eigen::VectorXd p(parameter_count());
  p.head(length_scales_.size()) = length_scales_.array().log().matrix();
  p[length_scales_.size()] = std::log(signal_variance_);
  return p;
}

Kernel Kernel::with_log_parameters(const Eigen::Ref<const Eigen::VectorXd>& log_parameters) const {
  if (log_parameters.size() != parameter_count()) throw Error("bo: kernel log-parameter vector has the wrong size");
  return Kernel(type_, log_parameters.head(length_scales_.size()).array().exp().matrix(),
                std::exp(log_parameters[length_scales_.size()]));
}

void Kernel::log_parameter_gradient(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                                    Eigen::Ref<Eigen::VectorXd> out) const {
  const Eigen::Index dim = a.size();
  double q = 0.0;
  for (Eigen::Index d = 0; d < dim; ++d) {
    const double t = (a[d] - b[d]) / length_scale(d);
    q += t * t;
  }
  // d q / d log l_d = -2 t_d^2, so d k / d log l_d = -2 t_d^2 dk/dq.
  const double dk_dq = derivative_of_q(q);
  if (isotropic()) {
    out[0] = -2.0 * q * dk_dq;
  } else {
    for (Eigen::Index d = 0; d < dim; ++d) {
      const double t = (a[d] - b[d]) / length_scales_[d];
      out[d] = -2.0 * t * t * dk_dq;
    }
  }
  out[length_scales_.size()] = value_of_q(q);  // d k / d log s2 = k
}

}  // namespace wbtune::bo
