#pragma once
// Shared fixtures for the controller tests: the iCub models and random states near a keyframe.
#include "wbtune/model/kinematics.hpp"
#include "wbtune/model/robot_model.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <random>
#include <string>

namespace wbtune::control::testing {

inline std::string model_path(const std::string& file) { return std::string(WBTUNE_SOURCE_DIR) + "/models/" + file; }
// A shipped robot by its description (models/NAME.robot.yaml): frame roles and sole polygons
// come from there, as in a scenario.
inline model::RobotModel load_robot(const std::string& description) {
  return model::RobotModel::load_description(model_path(description));
}
// Test-only models in tests/control/data.
inline std::string data_path(const std::string& file) {
  return std::string(WBTUNE_SOURCE_DIR) + "/tests/control/data/" + file;
}

// qpos displaced from `qpos0` by `velocity_step` (nv) through MuJoCo's integrator, so that free
// joints stay on the unit-quaternion manifold.
inline Eigen::VectorXd displaced(const model::RobotModel& model, const Eigen::VectorXd& qpos0,
                                 const Eigen::VectorXd& velocity_step) {
  Eigen::VectorXd q = qpos0;
  Eigen::VectorXd v = velocity_step;
  mj_integratePos(model.mj(), q.data(), v.data(), 1.0);
  return q;
}

inline Eigen::VectorXd random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace wbtune::control::testing
