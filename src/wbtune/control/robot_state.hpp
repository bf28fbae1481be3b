#pragma once
// The measured state of a robot in its model's coordinates: what a controller is given every
// control step and what the simulator reads out of its scene. Plain data, no dependencies
// beyond Eigen, so that a layer above can name it without the controller's headers.
#include <Eigen/Core>

namespace wbtune::control {

struct RobotState {
  Eigen::VectorXd qpos;  // nq of the controller's robot model
  Eigen::VectorXd qvel;  // nv
};

}  // namespace wbtune::control
