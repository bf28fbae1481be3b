#pragma once
// Whole-body centre of mass (m, world coordinates), on a subset of the world axes (x-y keeps
// a standing robot's CoM over its support polygon); rows and weights per axis as in
// AxisSubsetTask. The task is always named "com".
#include "wbtune/control/axis_subset_task.hpp"

namespace wbtune::control {

class ComTask : public AxisSubsetTask {
 public:
  ComTask(const model::RobotModel& model, const std::string& axes, double kp, double kd = -1.0);

  void update(const model::RobotModel& model, const model::RobotData& data) override;
  void set_reference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                     const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero());
  const Eigen::Vector3d& position() const { return position_; }  // current CoM, world

 private:
  Eigen::Vector3d reference_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  model::Matrix3X jacobian_;
};

}  // namespace wbtune::control
