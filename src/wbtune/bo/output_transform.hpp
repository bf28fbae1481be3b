#pragma once
// The map from the caller's costs y to the GP's targets t, refitted to all costs so far:
//   u = (y - offset) / scale                  (centring and, optionally, standardisation)
//   t = (psi_lambda(u) - m_w) / s_w           (only with Yeo-Johnson warping)
// psi_lambda is the Yeo-Johnson power transform; lambda maximises the likelihood that the
// warped costs are Gaussian. A stationary GP fits skewed costs badly (a few deep wells, or
// a long tail of very bad trials, dominate the variance); warping makes them closer to
// Gaussian. lambda is kept in [0, 2], where psi maps the real line onto itself, so every GP
// prediction maps back to a cost. The map is monotone increasing: minima stay minima.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace wbtune::bo {

enum class OutputWarping { none, yeo_johnson };

std::string to_string(OutputWarping warping);
OutputWarping output_warping_from_string(const std::string& name);

// psi_lambda(u) = ((1 + u)^lambda - 1) / lambda          for u >= 0 (log(1 + u) at 0),
//               = -((1 - u)^(2 - lambda) - 1) / (2 - lambda)  for u < 0 (-log(1 - u) at 2).
// lambda = 1 is the identity. All three throw wbtune::Error for lambda outside [0, 2].
double yeo_johnson(double lambda, double u);
double yeo_johnson_inverse(double lambda, double z);
// d psi^-1 / dz at z.
double yeo_johnson_inverse_derivative(double lambda, double z);

// lambda in [0, 2] maximising the Gaussian profile log likelihood of psi_lambda(u),
//   -n/2 log(var(psi_lambda(u))) + (lambda - 1) sum sign(u_i) log(1 + |u_i|),
// by golden-section search (deterministic). Needs at least 2 values.
double fit_yeo_johnson_lambda(const Eigen::VectorXd& u);

class OutputTransform {
 public:
  OutputTransform() = default;  // the identity

  // `offset` is the caller's prior mean (or the data mean); `standardize` divides by the
  // sample standard deviation (kept at 1 when all costs are equal). Warping needs at least
  // three costs (with fewer, or all equal, it is skipped) and standardised, centred costs.
  static OutputTransform fit(const std::vector<double>& ys, double offset, bool standardize, OutputWarping warping);

  double to_gp(double y) const;
  double from_gp(double t) const;
  double from_gp_derivative(double t) const;  // dy/dt, for delta-method variances

  double offset() const { return offset_; }
  double scale() const { return scale_; }
  bool warped() const { return warped_; }
  double lambda() const { return lambda_; }

  bool operator==(const OutputTransform&) const = default;

 private:
  double offset_ = 0.0;
  double scale_ = 1.0;
  bool warped_ = false;
  double lambda_ = 1.0;
  double warped_offset_ = 0.0;
  double warped_scale_ = 1.0;
};

}  // namespace wbtune::bo
