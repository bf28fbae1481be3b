#pragma once
// A scenario as a user writes it in YAML (scenario_loader.hpp): which robot and scene, which
// tasks with which gains, weights and waypoint trajectories (task_spec.hpp), which waypoint
// values form the optimisation variables omega, the disturbances (disturbance.hpp), when a
// trial ends, how it is scored and which optimiser tunes it. Paths are absolute once loaded
// (relative to the YAML file).
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/model/robot_model.hpp"
#include "wbtune/optimizers/optimizer_identity.hpp"
#include "wbtune/record/camera_settings.hpp"
#include "wbtune/scenario/disturbance.hpp"
#include "wbtune/scenario/scenario_context.hpp"
#include "wbtune/scenario/task_spec.hpp"
#include "wbtune/trajectory/optimizable_trajectory.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wbtune::scenario {

struct VariableSelection {
  int waypoint = 0;                     // index after insertions
  std::vector<std::string> coordinates; // subset of x, y, z
  bool time = false;
};

struct OptimizationSpec {
  std::string task;                          // the position task whose trajectory is tuned
  std::vector<double> insert_times;          // eq. 16: optimisation waypoints at t'
  std::vector<VariableSelection> variables;  // eq. 15
  enum class Bounds { MinMax, Box } bounds = Bounds::MinMax;
  trajectory::MinMaxBoundsOptions min_max;   // eq. 17 with time margins
  Eigen::VectorXd half_widths;               // Box: omega +- half_widths
  trajectory::GridResolution grid;
  // Which optimiser tunes it, as the file names it (optimizers/optimizer_identity.hpp; checked by
  // the registry at load): `optimizer` (default bo), `preset` and every kind's settings block.
  optimizers::OptimizerChoice optimizer;
  int max_trials = 30;                       // optimisation trials after the nominal one
  std::uint64_t seed = 1;
};

struct TerminationSpec {
  std::string task;             // goal checked on this task's point; default: optimised task
  double goal_tolerance = 0.03; // m
  double time_limit = 10.0;     // s
  double fall_height = 0.35;    // m, floating base only
  double fall_tilt = 0.7;       // rad
  double failure_cost = 10.0;   // normalised cost given to a fallen/unstable trial (at least)
};

struct ReportSpec {
  std::vector<double> snapshot_times;
  record::CameraSettings camera;  // the keys report.camera gives
  std::vector<int> surrogate_dims;  // omega components on the surrogate plot's axes
};

struct Scenario {
  std::string name;
  std::string file;           // absolute path of the YAML file
  std::string description;
  std::string robot_description;  // robot description YAML (absolute); empty for robot.model alone
  std::optional<model::RobotDescription> described_robot;  // its contents, read once at load
  std::string robot_model;    // controller's robot-only MJCF/URDF (absolute; the description's model)
  std::string scene;          // simulation scene MJCF (absolute)
  std::string keyframe;       // scene keyframe every trial starts from (default: the description's)
  double control_period = 0.01;
  bool contacts = false;      // both soles in contact (floating base)
  double friction = 1.0;
  std::optional<double> torque_limit;  // symmetric override, N m (the authors' +-24)
  std::vector<TaskSpec> tasks;
  OptimizationSpec optimisation;
  DisturbanceList disturbances;  // in file order (disturbance.hpp, disturbances/)
  TerminationSpec termination;
  cost::CostOptions cost;
  ReportSpec report;
  ScenarioContext context;  // the numbers that tell its disturbance instance (scenario_context.hpp)

  const TaskSpec& task(const std::string& name) const;  // throws Error listing the task names
};

}  // namespace wbtune::scenario
