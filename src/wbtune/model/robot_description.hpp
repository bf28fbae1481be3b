#pragma once
// The YAML robot description: brings any humanoid (MJCF or URDF) to wbtune by naming what the
// controller needs to know about it. Every key is optional except `model`:
//
//   model: robot.urdf            # MJCF or URDF, relative to this YAML file (or absolute)
//   base: floating               # fixed | floating | as_model (default). A URDF gets a free joint
//   base_position: [0, 0, 0.65]  #   on its root (floating) or its root placed here (fixed);
//   base_yaw: 3.14159            #   an MJCF must already be what `base` says
//   root: root_link              # the root body (default: the model's first body)
//   frames:                      # roles -> body or site names of the model
//     left_hand: l_hand
//     right_hand: r_hand
//     left_sole: l_sole          # soles: x forward, y left, z out of the sole (up when standing)
//     right_sole: r_sole
//     torso: chest
//     pelvis: root_link
//   contacts:                    # each sole's contact polygon: >= 3 points in its sole frame (m),
//     left_sole: [[-0.04, 0.03, 0], [0.1, 0.03, 0], [0.1, -0.03, 0], [-0.04, -0.03, 0]]
//     right_sole: [...]          #   on the sole plane (z = 0), any count and shape
//   torque_limits:               # joint -> N m: motors generated for a URDF (which has none);
//     r_elbow: 20                #   replaces placeholder efforts such as 50000
//   collisions: environment      # as_model (default) | environment: robot geoms touch only the
//                                #   environment (a URDF's meshes overlap at every joint)
//   keyframe: stand              # the initial state, a keyframe of the model, or
//   initial_posture: {r_elbow: 0.8}   # joint -> position on top of the model's qpos0
//   joint_actuators:             # joint -> actuator; default: every actuator's own joint
//     r_elbow: r_elbow_motor
//   velocity_limits:             # joint -> limit (rad/s or m/s, > 0); MuJoCo models carry none
//     r_elbow: 3.0
//
// Names are checked against the model by RobotModel::load_description; this reader checks
// structure, types and values, and every message is "FILE:LINE: key: problem".
#include "wbtune/model/robot_model.hpp"

#include <string>

namespace wbtune::model {

// Parses and checks the file, resolving the model path against the file's folder.
RobotDescription read_robot_description(const std::string& yaml_file);

}  // namespace wbtune::model
