#pragma once
// A task turns the robot state into a weighted least-squares term  A qdd ~= b  on the joint
// accelerations (TSID style). It knows nothing of the QP: the formulation only reads A, b and
// the per-row weights. The control law is the same for every task:
//   a_des = a_ref + Kp e + Kd de,   A = J,   b = a_des - Jdot qdot
// where e/de are the position/velocity errors (reference minus current).
#include "wbtune/model/kinematics.hpp"
#include "wbtune/model/robot_model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wbtune::control {

// Kd = 2 sqrt(Kp) gives a critically damped error for a unit-mass second-order system.
double critical_damping(double kp);

class Task {
 public:
  // `dimension` rows over `nv` accelerations; kd < 0 means critical_damping(kp).
  Task(std::string name, int dimension, int nv, double kp, double kd = -1.0);
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const { return name_; }
  int dimension() const { return static_cast<int>(b_.size()); }

  // Recomputes A, b, e and de for the state last given to model::update().
  virtual void update(const model::RobotModel& model, const model::RobotData& data) = 0;

  // Adds  A' W A  to the lower triangle (diagonal included) of the (nv x nv) Hessian block,
  // leaving its strictly upper part untouched, and  -A' W b  to the gradient. Virtual so that
  // sparse tasks (joint posture) can skip the dense product.
  virtual void accumulate(Eigen::Ref<Eigen::MatrixXd> hessian, Eigen::Ref<Eigen::VectorXd> gradient) const;

  const Eigen::MatrixXd& matrix() const { return A_; }
  const Eigen::VectorXd& vector() const { return b_; }
  const Eigen::VectorXd& weights() const { return weights_; }
  const Eigen::VectorXd& error() const { return error_; }
  const Eigen::VectorXd& error_rate() const { return error_rate_; }

  // Weights may change at every step (the paper modulates the hand z weight over time).
  void set_weight(double weight);                   // same weight on every row
  void set_weights(const Eigen::VectorXd& weights);  // one per row, >= 0
  double kp() const { return kp_; }
  double kd() const { return kd_; }

 protected:
  // Derived tasks expose rows by meaning (set_axis_weight, set_joint_weight).
  void set_row_weight(int row, double weight);
  // b = a_ref + Kp e + Kd de - drift, with e/de already in error_/error_rate_.
  void apply_law(const Eigen::Ref<const Eigen::VectorXd>& reference_acceleration,
                 const Eigen::Ref<const Eigen::VectorXd>& drift);

  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  Eigen::VectorXd weights_;
  Eigen::VectorXd error_, error_rate_;

 private:
  void check_weight(double weight) const;
  void set_gains(double kp, double kd);  // kd < 0: critical damping
  std::string name_;
  double kp_ = 0.0, kd_ = 0.0;
  mutable Eigen::VectorXd row_;  // scratch for accumulate(), sized once
  mutable std::vector<Eigen::Index> nonzeros_;
};

}  // namespace wbtune::control
