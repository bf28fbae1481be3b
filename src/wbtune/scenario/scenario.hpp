#pragma once
// A scenario as a user writes it in YAML (scenario_loader.hpp): which robot and scene, which
// tasks with which gains, weights and waypoint trajectories, which waypoint values form the
// optimisation variables omega, the disturbances, when a trial ends, how it is scored and
// which optimiser tunes it. Paths are absolute once loaded (relative to the YAML file).
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/trajectory/optimisable_trajectory.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wbtune::scenario {

enum class TaskType { Position, Orientation, Com, Posture, JointPosture };

// Waypoints of a Cartesian task, one row per waypoint (x, y, z), relative to the task's
// point at the start of the trial (the paper's z_start = 0) unless `absolute`.
struct TrajectorySpec {
  Eigen::MatrixXd points;
  Eigen::VectorXd times;       // empty: derived from max_velocity (segment length / v_max)
  double max_velocity = 0.1;   // m/s, the authors' default
  bool absolute = false;
};

// Lowers one axis' weight between waypoints, as the authors did with their generator's
// variance: w(t) = 1 - (1 - min) sin^2(pi s) times the task weight, s the position of t
// within its segment (1 at every waypoint, `min` mid-segment).
struct WeightModulation {
  int axis = 2;
  double min = 0.01;
};

struct TaskSpec {
  std::string name;
  TaskType type = TaskType::Position;
  std::string frame;                            // position/orientation tasks
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // point in the frame (position task)
  std::string axes = "xyz";
  double kp = 0.0;
  double kd = -1.0;                             // < 0: 2 sqrt(kp)
  Eigen::VectorXd weights;                      // one value, or one per row
  std::vector<std::string> joints;              // joint posture
  Eigen::VectorXd joint_reference;              // joint posture; empty = initial posture
  std::vector<std::pair<std::string, double>> joint_weights;  // posture: per-joint weights
  std::optional<TrajectorySpec> trajectory;     // position task: waypoints to follow
  std::optional<WeightModulation> weight_modulation;
};

struct VariableSelection {
  int waypoint = 0;                     // index after insertions
  std::vector<std::string> coordinates; // subset of x, y, z
  bool time = false;
};

struct OptimisationSpec {
  std::string task;                          // the position task whose trajectory is tuned
  std::vector<double> insert_times;          // eq. 16: optimisation waypoints at t'
  std::vector<VariableSelection> variables;  // eq. 15
  enum class Bounds { MinMax, Box } bounds = Bounds::MinMax;
  trajectory::MinMaxBoundsOptions min_max;   // eq. 17 with time margins
  Eigen::VectorXd half_widths;               // Box: omega +- half_widths
  trajectory::GridResolution grid;
  std::string optimizer = "bo";              // bo | random
  std::string preset = "paper";              // paper | default
  nlohmann::json bo_overrides = nlohmann::json::object();  // partial bo::Settings
  int max_trials = 30;                       // optimisation trials after the nominal one
  std::uint64_t seed = 1;
};

struct ObstacleSpec {
  std::string body;     // mocap body of the scene
  double time = 1.0;    // s: when it is teleported into place
  std::string task;     // its position is relative to this task's start point ...
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // ... plus this offset (world axes)
};

struct PayloadSpec {
  std::string body;    // scene body whose mass is set (inertia scaled with it)
  double mass = 1.0;   // kg
  // The controller's robot model lacks the payload; when it is told, it compensates the
  // payload's weight, applied at `offset` (its centre of mass) in the robot frame `frame`.
  bool known_to_controller = false;
  // The mass the controller assumes (kg): a payload whose mass is only estimated, e.g. the
  // arm's rated payload, leaves the difference unmodelled. Defaults to `mass`.
  double modelled_mass = 1.0;
  std::string frame;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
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
  nlohmann::json camera = nlohmann::json::object();
  std::vector<int> surrogate_dims;  // omega components on the surrogate plot's axes
};

struct Scenario {
  std::string name;
  std::string file;           // absolute path of the YAML file
  std::string description;
  std::string robot_model;    // controller's robot-only MJCF/URDF (absolute)
  std::string scene;          // simulation scene MJCF (absolute)
  std::string keyframe;       // scene keyframe every trial starts from
  double control_period = 0.01;
  bool contacts = false;      // both soles in contact (floating base)
  double friction = 1.0;
  std::optional<double> torque_limit;  // symmetric override, N m (the authors' +-24)
  std::vector<TaskSpec> tasks;
  OptimisationSpec optimisation;
  std::vector<ObstacleSpec> obstacles;
  std::vector<PayloadSpec> payloads;
  TerminationSpec termination;
  cost::CostOptions cost;
  ReportSpec report;

  const TaskSpec& task(const std::string& name) const;  // throws Error listing the task names
};

}  // namespace wbtune::scenario
