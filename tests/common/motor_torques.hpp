#pragma once
// What the tests of the torque path read back: a joint's index among the robot model's actuated
// joints, and the torque the scene's motor on that joint applies (ctrl x gain x gear).
#include "wbtune/model/robot_model.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <string>

inline int actuated_index(const wbtune::model::RobotModel& robot, const std::string& joint) {
  const auto& names = robot.actuated_joint_names();
  return static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
}

inline double applied_motor_torque(const mjModel* m, const mjData* d, const std::string& joint) {
  const int a = mj_name2id(m, mjOBJ_ACTUATOR, joint.c_str());
  return d->ctrl[a] * m->actuator_gainprm[a * mjNGAIN] * m->actuator_gear[6 * a];
}
