#pragma once
// The tasks of one trial: every task of the scenario added to the controller by its type
// (task_registry.hpp) with its reference at the initial state, and the trajectory tasks driven
// along their waypoints before each control step (references, and the weight modulation).
// The optimised task follows the trajectory with omega applied; the others their own.
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/trajectory/waypoint_trajectory.hpp"

#include <map>
#include <string>
#include <vector>

namespace wbtune::scenario {

// A task whose point follows waypoints.
struct DrivenTask {
  control::PositionTask* task;
  const TaskSpec* spec;
  trajectory::WaypointTrajectory trajectory;
  Eigen::Vector3d origin;  // added to the waypoints (the start point, or zero for world waypoints)
  Eigen::VectorXd base_weights;

  // The last waypoint in world coordinates.
  Eigen::Vector3d goal() const;
};

class TrialTasks {
 public:
  // Throws Error "FILE: tasks.NAME: ..." for a frame or joint the robot lacks, a bad weight.
  TrialTasks(const Scenario& s, TaskBuildContext& context, const trajectory::WaypointTrajectory& optimised);
  TrialTasks(const TrialTasks&) = delete;
  TrialTasks& operator=(const TrialTasks&) = delete;

  // References (and modulated weights) of the driven tasks at trial time t.
  void drive(double t);

  const std::vector<DrivenTask>& driven() const { return driven_; }
  const DrivenTask& scored() const { return *scored_; }     // the optimised task
  const DrivenTask& goal_task() const { return *goal_task_; }  // decides success
  // Each driven task's origin by name (for disturbances placed relative to a task).
  const std::map<std::string, Eigen::Vector3d>& starts() const { return starts_; }

 private:
  std::vector<DrivenTask> driven_;
  const DrivenTask* scored_ = nullptr;
  const DrivenTask* goal_task_ = nullptr;
  std::map<std::string, Eigen::Vector3d> starts_;
};

// The trajectory of a task spec in trial coordinates (relative to the task's start point unless
// the spec says world), with the spec's times or times from its maximum velocity.
trajectory::WaypointTrajectory make_trajectory(const TrajectorySpec& spec, const std::string& task_name);

}  // namespace wbtune::scenario
