#include "wbtune/bo/output_transform.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace wbtune::bo {

namespace {
const EnumNames<OutputWarping>& output_warping_names() {
  static const EnumNames<OutputWarping> names{{OutputWarping::none, "none"},
                                              {OutputWarping::yeo_johnson, "yeo_johnson"}};
  return names;
}
}  // namespace

std::string to_string(OutputWarping value) { return output_warping_names().name(value); }

OutputWarping output_warping_from_string(const std::string& name) {
  return output_warping_names().parse(name, "bo settings: output_warping");
}

namespace {

void check_lambda(double lambda) {
  if (!(lambda >= 0.0 && lambda <= 2.0)) {
    std::ostringstream msg;
    msg << "bo: Yeo-Johnson lambda is " << lambda << "; expected a value in [0, 2]";
    throw Error(msg.str());
  }
}

// expm1/log1p forms keep full precision for lambda near 0 or 2 and for small |u|.
double power_branch(double power, double magnitude) {
  return power == 0.0 ? std::log1p(magnitude) : std::expm1(power * std::log1p(magnitude)) / power;
}
double power_branch_inverse(double power, double z) {
  return power == 0.0 ? std::expm1(z) : std::expm1(std::log1p(power * z) / power);
}
double power_branch_inverse_derivative(double power, double z) {
  return power == 0.0 ? std::exp(z) : std::exp((1.0 / power - 1.0) * std::log1p(power * z));
}

// The mean and the sample standard deviation (n - 1), summed in index order.
void mean_and_deviation(const Eigen::VectorXd& v, double& mean, double& deviation) {
  const auto n = static_cast<double>(v.size());
  double sum = 0.0;
  for (double x : v) sum += x;
  mean = sum / n;
  double sum_squares = 0.0;
  for (double x : v) sum_squares += (x - mean) * (x - mean);
  deviation = std::sqrt(sum_squares / (n - 1.0));
}

}  // namespace

double yeo_johnson(double lambda, double u) {
  check_lambda(lambda);
  return u >= 0.0 ? power_branch(lambda, u) : -power_branch(2.0 - lambda, -u);
}

double yeo_johnson_inverse(double lambda, double z) {
  check_lambda(lambda);
  return z >= 0.0 ? power_branch_inverse(lambda, z) : -power_branch_inverse(2.0 - lambda, -z);
}

double yeo_johnson_inverse_derivative(double lambda, double z) {
  check_lambda(lambda);
  return z >= 0.0 ? power_branch_inverse_derivative(lambda, z) : power_branch_inverse_derivative(2.0 - lambda, -z);
}

double fit_yeo_johnson_lambda(const Eigen::VectorXd& u) {
  if (u.size() < 2) throw Error("bo: fitting a Yeo-Johnson lambda needs at least 2 values");
  double log_jacobian_sum = 0.0;
  for (double v : u) log_jacobian_sum += std::copysign(std::log1p(std::abs(v)), v);
  const double n = static_cast<double>(u.size());
  Eigen::VectorXd warped(u.size());
  auto log_likelihood = [&](double lambda) {
    for (Eigen::Index i = 0; i < u.size(); ++i) warped[i] = yeo_johnson(lambda, u[i]);
    const double variance = (warped.array() - warped.mean()).square().sum() / n;
    return -0.5 * n * std::log(std::max(variance, 1e-300)) + (lambda - 1.0) * log_jacobian_sum;
  };
  // The profile likelihood is unimodal in lambda in practice; 60 golden sections shrink
  // [0, 2] to 2 x 0.618^60, far below any precision that matters.
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double low = 0.0, high = 2.0;
  double left = high - ratio * (high - low), right = low + ratio * (high - low);
  double left_value = log_likelihood(left), right_value = log_likelihood(right);
  for (int iteration = 0; iteration < 60; ++iteration) {
    if (left_value > right_value) {
      high = right;
      right = left;
      right_value = left_value;
      left = high - ratio * (high - low);
      left_value = log_likelihood(left);
    } else {
      low = left;
      left = right;
      left_value = right_value;
      right = low + ratio * (high - low);
      right_value = log_likelihood(right);
    }
  }
  // The ends are candidates too: the optimum is often on the boundary for strong skew.
  double best = 0.5 * (low + high);
  double best_value = log_likelihood(best);
  for (double end : {0.0, 2.0}) {
    const double value = log_likelihood(end);
    if (value > best_value) {
      best = end;
      best_value = value;
    }
  }
  return best;
}

OutputTransform OutputTransform::fit(const std::vector<double>& ys, double offset, bool standardize,
                                     OutputWarping warping) {
  OutputTransform t;
  t.offset_ = offset;
  const auto n = static_cast<Eigen::Index>(ys.size());
  if (n < 2) return t;
  const Eigen::Map<const Eigen::VectorXd> y(ys.data(), n);
  double mean = 0.0, deviation = 0.0;
  mean_and_deviation(y, mean, deviation);
  const bool all_equal = !(deviation > 1e-12 * std::max(1.0, std::abs(mean)));
  if (standardize && !all_equal) t.scale_ = deviation;
  if (warping == OutputWarping::none || n < 3 || all_equal) return t;
  if (!standardize) throw Error("bo: output warping needs standardised outputs (standardize_outputs = true)");

  Eigen::VectorXd u(n);
  for (Eigen::Index i = 0; i < n; ++i) u[i] = (y[i] - t.offset_) / t.scale_;
  t.lambda_ = fit_yeo_johnson_lambda(u);
  for (Eigen::Index i = 0; i < n; ++i) u[i] = yeo_johnson(t.lambda_, u[i]);
  double warped_mean = 0.0, warped_deviation = 0.0;
  mean_and_deviation(u, warped_mean, warped_deviation);
  // psi is strictly increasing, so distinct costs stay distinct and the deviation is > 0.
  if (!(warped_deviation > 0.0)) return t;
  t.warped_ = true;
  t.warped_offset_ = warped_mean;
  t.warped_scale_ = warped_deviation;
  return t;
}

double OutputTransform::to_gp(double y) const {
  const double u = (y - offset_) / scale_;
  if (!warped_) return u;
  return (yeo_johnson(lambda_, u) - warped_offset_) / warped_scale_;
}

double OutputTransform::from_gp(double t) const {
  if (!warped_) return offset_ + scale_ * t;
  return offset_ + scale_ * yeo_johnson_inverse(lambda_, warped_offset_ + warped_scale_ * t);
}

double OutputTransform::from_gp_derivative(double t) const {
  if (!warped_) return scale_;
  return scale_ * warped_scale_ * yeo_johnson_inverse_derivative(lambda_, warped_offset_ + warped_scale_ * t);
}

}  // namespace wbtune::bo
