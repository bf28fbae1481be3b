#pragma once
// Orientation of a frame, on all three or a subset of the world rotation axes (rad; rows and
// weights per axis as in AxisSubsetTask). The error is the rotation vector log(R_ref R') in
// world coordinates, which is exact for large errors (unlike Euler-angle differences) and
// consistent with the world-axis angular Jacobian.
#include "wbtune/control/axis_subset_task.hpp"

namespace wbtune::control {

// Rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix.
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& rotation);

class OrientationTask : public AxisSubsetTask {
 public:
  OrientationTask(const model::RobotModel& model, std::string name, const std::string& frame,
                  const std::string& axes, double kp, double kd = -1.0);

  void update(const model::RobotModel& model, const model::RobotData& data) override;

  // Desired frame axes in world coordinates, angular velocity/acceleration in world axes.
  void set_reference(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& angular_velocity = Eigen::Vector3d::Zero(),
                     const Eigen::Vector3d& angular_acceleration = Eigen::Vector3d::Zero());
  const Eigen::Matrix3d& rotation() const { return rotation_; }  // current frame axes, world

 private:
  model::Frame frame_;
  Eigen::Matrix3d reference_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  model::Matrix6X jacobian_;
};

}  // namespace wbtune::control
