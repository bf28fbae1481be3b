#include "wbtune/control/orientation_task.hpp"

#include "wbtune/common/error.hpp"

#include <Eigen/Geometry>

namespace wbtune::control {

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd angle_axis(rotation);
  return angle_axis.angle() * angle_axis.axis();
}

OrientationTask::OrientationTask(const model::RobotModel& model, std::string name, const std::string& frame,
                                 const std::string& axes, double kp, double kd)
    : AxisSubsetTask(name, "orientation task '" + name + "'", axes, model.nv(), kp, kd), frame_(model.frame(frame)) {
  jacobian_.resize(6, model.nv());
}

void OrientationTask::set_reference(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& angular_velocity,
                                    const Eigen::Vector3d& angular_acceleration) {
  require_finite_reference(rotation, angular_velocity, angular_acceleration);
  if (!(rotation.transpose() * rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || rotation.determinant() < 0.0)
    throw Error(label() + ": reference is not a rotation matrix");
  reference_rotation_ = rotation;
  reference_velocity_ = angular_velocity;
  reference_acceleration_ = angular_acceleration;
}

void OrientationTask::update(const model::RobotModel& model, const model::RobotData& data) {
  rotation_ = model::frame_pose(model, data, frame_).rotation;
  const Eigen::Vector3d error = rotation_log(reference_rotation_ * rotation_.transpose());
  const model::Vector6 velocity = model::frame_velocity(model, data, frame_);
  const model::Vector6 drift = model::frame_drift(model, data, frame_);
  model::frame_jacobian(model, data, frame_, Eigen::Vector3d::Zero(), jacobian_);
  apply_law_on_axes(jacobian_.bottomRows<3>(), error, reference_velocity_ - velocity.tail<3>(), drift.tail<3>());
}

}  // namespace wbtune::control
