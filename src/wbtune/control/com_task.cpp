#include "wbtune/control/com_task.hpp"

namespace wbtune::control {

ComTask::ComTask(const model::RobotModel& model, const std::string& axes, double kp, double kd)
    : AxisSubsetTask("com", "CoM task", axes, model.nv(), kp, kd) {
  jacobian_.resize(3, model.nv());
}

void ComTask::set_reference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                            const Eigen::Vector3d& acceleration) {
  require_finite_reference(position, velocity, acceleration);
  reference_position_ = position;
  reference_velocity_ = velocity;
  reference_acceleration_ = acceleration;
}

void ComTask::update(const model::RobotModel& model, const model::RobotData& data) {
  position_ = model::com_position(model, data);
  const Eigen::Vector3d velocity = model::com_velocity(model, data);
  const Eigen::Vector3d drift = model::com_drift(model, data);
  model::com_jacobian(model, data, jacobian_);
  apply_law_on_axes(jacobian_, reference_position_ - position_, reference_velocity_ - velocity, drift);
}

}  // namespace wbtune::control
