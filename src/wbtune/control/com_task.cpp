#include "wbtune/control/com_task.hpp"

#include "wbtune/common/error.hpp"

namespace wbtune::control {

ComTask::ComTask(const model::RobotModel& model, const std::string& axes, double kp, double kd)
    : Task("com", static_cast<int>(parse_axes(axes, "CoM task").size()), model.nv(), kp, kd),
      axes_(parse_axes(axes, "CoM task")) {
  jacobian_.resize(3, model.nv());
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
  apply_law_on_axes(axes_, jacobian_, reference_position_ - position_, reference_velocity_ - velocity,
                    reference_acceleration_, drift);
}

}  // namespace wbtune::control
