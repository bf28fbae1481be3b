#include "wbtune/control/position_task.hpp"

#include "wbtune/common/error.hpp"

#include <memory>

namespace wbtune::control {

PositionTask::PositionTask(const model::RobotModel& model, std::string name, const std::string& frame,
                           const Eigen::Vector3d& offset, const std::string& axes, double kp, double kd)
    : AxisSubsetTask(name, "position task '" + name + "'", axes, model.nv(), kp, kd),
      frame_(model.frame(frame)),
      offset_(offset) {
  if (!offset.allFinite()) throw Error(label() + ": offset must be finite");
  jacobian_.resize(6, model.nv());
}

void PositionTask::set_reference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                 const Eigen::Vector3d& acceleration) {
  require_finite_reference(position, velocity, acceleration);
  reference_position_ = position;
  reference_velocity_ = velocity;
  reference_acceleration_ = acceleration;
}

void PositionTask::update(const model::RobotModel& model, const model::RobotData& data) {
  position_ = model::point_position(model, data, frame_, offset_);
  const model::Vector6 velocity = model::frame_velocity(model, data, frame_, offset_);
  const model::Vector6 drift = model::frame_drift(model, data, frame_, offset_);
  model::frame_jacobian(model, data, frame_, offset_, jacobian_);
  apply_law_on_axes(jacobian_.topRows<3>(), reference_position_ - position_, reference_velocity_ - velocity.head<3>(),
                    drift.head<3>());
}

std::unique_ptr<PositionTask> make_torso_position_task(const model::RobotModel& model, const std::string& axes,
                                                       double kp, double kd) {
  const std::string& frame = model.description().torso_frame;
  if (frame.empty()) throw Error("torso position task: the robot description names no torso frame");
  return std::make_unique<PositionTask>(model, "torso", frame, Eigen::Vector3d::Zero(), axes, kp, kd);
}

}  // namespace wbtune::control
