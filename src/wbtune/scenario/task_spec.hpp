#pragma once
// One task of a scenario as written in YAML: the fields every task type shares (name, gains,
// weights, an optional waypoint trajectory) and the type's own definition, which knows how to
// add the task to a controller. Task types are registered in task_registry.cpp; each one
// lives in tasks/ and reads its own keys. A definition is immutable once read, so scenarios
// share it when copied.
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/task.hpp"
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/model/kinematics.hpp"
#include "wbtune/model/robot_model.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>

namespace wbtune::scenario {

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

struct TaskSpec;

// What a task definition builds on: the robot at the trial's initial state.
struct TaskBuildContext {
  const model::RobotModel& robot;
  const model::RobotData& data;  // kinematics updated at the initial state
  const Eigen::VectorXd& initial_qpos;
  control::WholeBodyController& controller;
};

// The task a definition added, and its point when waypoints can drive it (else null).
struct BuiltTask {
  control::Task* task = nullptr;
  control::PositionTask* point = nullptr;
};

class TaskDefinition {
 public:
  virtual ~TaskDefinition() = default;
  // Adds the task to ctx.controller with its reference at the initial state. Throws Error
  // (frame or joint names the robot lacks) without the file prefix, which the caller adds.
  virtual BuiltTask add_to(const TaskSpec& spec, TaskBuildContext& ctx) const = 0;
  // The controller's own name for the task when it has one ("com", "posture"): at most one
  // such task per scenario. Empty otherwise.
  virtual std::string controller_name() const { return {}; }
};

struct TaskSpec {
  std::string name;
  std::string type;           // its registry name (task_registry.hpp)
  double kp = 0.0;
  double kd = -1.0;           // < 0: 2 sqrt(kp)
  Eigen::VectorXd weights;    // one value, or one per row
  std::optional<TrajectorySpec> trajectory;  // only for types whose point follows waypoints
  std::optional<WeightModulation> weight_modulation;
  std::shared_ptr<const TaskDefinition> definition;
};

}  // namespace wbtune::scenario
