#include "wbtune/control/task.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/control/zero_skipping_products.hpp"

#include <cmath>

namespace wbtune::control {

double critical_damping(double kp) { return 2.0 * std::sqrt(kp); }

Task::Task(std::string name, int dimension, int nv, double kp, double kd) : name_(std::move(name)) {
  if (dimension <= 0 || nv <= 0)
    throw Error("task '" + name_ + "': dimension " + std::to_string(dimension) + " and nv " +
                std::to_string(nv) + " must be positive");
  A_ = Eigen::MatrixXd::Zero(dimension, nv);
  b_ = Eigen::VectorXd::Zero(dimension);
  weights_ = Eigen::VectorXd::Ones(dimension);
  error_ = Eigen::VectorXd::Zero(dimension);
  error_rate_ = Eigen::VectorXd::Zero(dimension);
  row_ = Eigen::VectorXd::Zero(nv);
  nonzeros_.reserve(static_cast<std::size_t>(nv));
  set_gains(kp, kd);
}

void Task::accumulate(Eigen::Ref<Eigen::MatrixXd> hessian, Eigen::Ref<Eigen::VectorXd> gradient) const {
  // One rank-1 update per row (tasks have 1-6 rows), skipping the Jacobian's zero columns
  // (dofs outside the chain).
  for (Eigen::Index r = 0; r < A_.rows(); ++r) {
    const double w = weights_[r];
    if (w == 0.0) continue;
    row_ = A_.row(r).transpose();
    add_weighted_outer_product_lower(hessian, row_, w, nonzeros_);
    gradient -= (w * b_[r]) * row_;
  }
}

void Task::check_weight(double weight) const {
  if (!std::isfinite(weight) || weight < 0.0)
    throw Error("task '" + name_ + "': weight " + number_text(weight) + " must be finite and >= 0");
}

void Task::set_weight(double weight) {
  check_weight(weight);
  weights_.setConstant(weight);
}

void Task::set_weights(const Eigen::VectorXd& weights) {
  if (weights.size() != weights_.size())
    throw Error("task '" + name_ + "': " + std::to_string(weights.size()) + " weights given, expected " +
                std::to_string(weights_.size()));
  for (Eigen::Index i = 0; i < weights.size(); ++i) check_weight(weights[i]);
  weights_ = weights;
}

void Task::set_row_weight(int row, double weight) {
  if (row < 0 || row >= dimension())
    throw Error("task '" + name_ + "': row " + std::to_string(row) + " out of range [0, " +
                std::to_string(dimension()) + ")");
  check_weight(weight);
  weights_[row] = weight;
}

void Task::set_gains(double kp, double kd) {
  if (!std::isfinite(kp) || kp < 0.0)
    throw Error("task '" + name_ + "': Kp " + number_text(kp) + " must be finite and >= 0");
  if (kd < 0.0) kd = critical_damping(kp);
  if (!std::isfinite(kd)) throw Error("task '" + name_ + "': Kd must be finite");
  kp_ = kp;
  kd_ = kd;
}

void Task::apply_law(const Eigen::Ref<const Eigen::VectorXd>& reference_acceleration,
                     const Eigen::Ref<const Eigen::VectorXd>& drift) {
  b_ = reference_acceleration + kp_ * error_ + kd_ * error_rate_ - drift;
}

}  // namespace wbtune::control
