#pragma once
// The YAML robot description: lets a user bring a published robot model (MJCF or URDF) by
// naming which of its frames are the root, hands, soles and torso. Example:
//
//   model: icub.urdf             # MJCF or URDF, relative to this YAML file (or absolute)
//   root: root_link              # required
//   frames:                      # optional; each a body or site name of the model
//     left_hand: l_hand
//     right_hand: r_hand
//     left_sole: l_sole
//     right_sole: r_sole
//     torso: chest
//   joint_actuators:             # optional joint -> actuator; default: every actuator
//     r_elbow: r_elbow_motor
//   velocity_limits:             # optional joint -> limit (rad/s or m/s, > 0)
//     r_elbow: 3.0
#include "wbtune/model/robot_model.hpp"

#include <string>

namespace wbtune::model {

// Parses the file and checks its structure (known keys, types, required fields), resolving
// the model path. Names are checked against the model by RobotModel::load_description.
// Throws Error naming the YAML file, the key and the offending value.
RobotDescription read_robot_description(const std::string& yaml_file);

}  // namespace wbtune::model
