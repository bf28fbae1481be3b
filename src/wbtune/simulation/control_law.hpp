#pragma once
// What the simulator needs of a controller, and nothing more: the robot model it commands (the
// simulator maps that model's joints and actuators into the scene by name) and one command per
// control period. The simulator owns this interface; a controller is adapted to it by a thin
// class (whole_body_control_law.hpp for control::WholeBodyController), so the simulator does
// not depend on any controller's headers, and a test can step a stub.
#include "wbtune/control/robot_state.hpp"
#include "wbtune/model/robot_model.hpp"

#include <Eigen/Core>

namespace wbtune::simulation {

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  // The robot model whose coordinates `state` is in and whose actuators the torques drive.
  virtual const model::RobotModel& model() const = 0;
  // The actuator torques (model().nu(), in the model's actuator order) at `state`, simulation
  // time `time`. May throw: the simulator then ends the trial as a controller failure. The
  // reference stays valid until the next call.
  virtual const Eigen::VectorXd& command(const control::RobotState& state, double time) = 0;
};

}  // namespace wbtune::simulation
