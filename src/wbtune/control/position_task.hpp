#pragma once
// Cartesian position (m) of a point fixed on a frame (e.g. 5 cm ahead of the hand), on any
// subset of the world axes; each selected axis is one row with its own weight
// (AxisSubsetTask). References are in world coordinates.
#include "wbtune/control/axis_subset_task.hpp"

#include <memory>

namespace wbtune::control {

class PositionTask : public AxisSubsetTask {
 public:
  // `offset` is the point in frame coordinates; `axes` a subset of "xyz" (world axes).
  PositionTask(const model::RobotModel& model, std::string name, const std::string& frame,
               const Eigen::Vector3d& offset, const std::string& axes, double kp, double kd = -1.0);

  void update(const model::RobotModel& model, const model::RobotData& data) override;

  // Reference in world coordinates (all three axes; unselected ones are ignored).
  void set_reference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                     const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero());

  const Eigen::Vector3d& position() const { return position_; }  // current point, world
  const Eigen::Vector3d& reference_position() const { return reference_position_; }
  const model::Frame& frame() const { return frame_; }
  const Eigen::Vector3d& offset() const { return offset_; }

 private:
  model::Frame frame_;
  Eigen::Vector3d offset_;
  Eigen::Vector3d reference_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  model::Matrix6X jacobian_;
};

// Position task on the robot description's torso frame (the paper's "torso Cartesian" task).
std::unique_ptr<PositionTask> make_torso_position_task(const model::RobotModel& model, const std::string& axes,
                                                       double kp, double kd = -1.0);

}  // namespace wbtune::control
