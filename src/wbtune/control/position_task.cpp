#include "wbtune/control/position_task.hpp"

#include "wbtune/common/error.hpp"

#include <memory>

namespace wbtune::control {

PositionTask::PositionTask(const model::RobotModel& model, std::string name, const std::string& frame,
                           const Eigen::Vector3d& offset, const std::string& axes, double kp, double kd)
    : Task(name, static_cast<int>(parse_axes(axes, "position task '" + name + "'").size()), model.nv(), kp, kd),
      frame_(model.frame(frame)),
      offset_(offset),
      axes_(parse_axes(axes, "position task '" + name + "'")) {
  if (!offset.allFinite()) throw Error("position task '" + name + "': offset must be finite");
  jacobian_.resize(6, model.nv());
}

void PositionTask::set_reference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                 const Eigen::Vector3d& acceleration) {
  if (!position.allFinite() || !velocity.allFinite() || !acceleration.allFinite())
    throw Error("position task '" + name() + "': reference must be finite");
  reference_position_ = position;
  reference_velocity_ = velocity;
  reference_acceleration_ = acceleration;
}

void PositionTask::set_axis_weight(int axis, double weight) {
  for (std::size_t row = 0; row < axes_.size(); ++row)
    if (axes_[row] == axis) return set_row_weight(static_cast<int>(row), weight);
  throw Error("position task '" + name() + "': axis " + std::to_string(axis) + " is not one of its axes");
}

void PositionTask::update(const model::RobotModel& model, const model::RobotData& data) {
  position_ = model::point_position(model, data, frame_, offset_);
  const model::Vector6 velocity = model::frame_velocity(model, data, frame_, offset_);
  const model::Vector6 drift = model::frame_drift(model, data, frame_, offset_);
  model::frame_jacobian(model, data, frame_, offset_, jacobian_);
  apply_law_on_axes(axes_, jacobian_.topRows<3>(), reference_position_ - position_,
                    reference_velocity_ - velocity.head<3>(), reference_acceleration_, drift.head<3>());
}

std::unique_ptr<PositionTask> make_torso_position_task(const model::RobotModel& model, const std::string& axes,
                                                       double kp, double kd) {
  const std::string& frame = model.description().torso_frame;
  if (frame.empty()) throw Error("torso position task: the robot description names no torso frame");
  return std::make_unique<PositionTask>(model, "torso", frame, Eigen::Vector3d::Zero(), axes, kp, kd);
}

}  // namespace wbtune::control
