#include "wbtune/control/com_task.hpp"

#include "wbtune/common/error.hpp"

namespace wbtune::control {

ComTask::ComTask(const model::RobotModel& model, const std::string& axes, double kp, double kd)
    : Task("com", static_cast<int>(parse_axes(axes, "CoM task").size()), model.nv(), kp, kd),
      axes_(parse_axes(axes, "CoM task")) {
  jacobian_.resize(3, model.nv());
  selected_reference_acceleration_.resize(dimension());
  selected_drift_.resize(dimension());
}

void ComTask::set_reference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                            const Eigen::Vector3d& acceleration) {
  if (!position.allFinite() || !velocity.allFinite() || !acceleration.allFinite())
    throw Error("CoM task: reference must be finite");
  reference_position_ = position;
  reference_velocity_ = velocity;
  reference_acceleration_ = acceleration;
}

void ComTask::update(const model::RobotModel& model, const model::RobotData& data) {
  position_ = model::com_position(model, data);
  const Eigen::Vector3d velocity = model::com_velocity(model, data);
  const Eigen::Vector3d drift = model::com_drift(model, data);
  model::com_jacobian(model, data, jacobian_);
  for (std::size_t row = 0; row < axes_.size(); ++row) {
    const int axis = axes_[row];
    const auto r = static_cast<Eigen::Index>(row);
    A_.row(r) = jacobian_.row(axis);
    error_[r] = reference_position_[axis] - position_[axis];
    error_rate_[r] = reference_velocity_[axis] - velocity[axis];
    selected_reference_acceleration_[r] = reference_acceleration_[axis];
    selected_drift_[r] = drift[axis];
  }
  apply_law(selected_reference_acceleration_, selected_drift_);
}

}  // namespace wbtune::control
