#pragma once
// What one trial asks of whoever runs it, for a program outside wbtune that runs it on a real
// robot or in another simulator (execution/ writes it to files and reads the log back): omega,
// every waypoint-driven task's reference in world coordinates (its origin is the task's point at
// the trial's initial state, so it is computed from the keyframe, exactly as wbtune's own rollout
// computes it), the tasks that hold their initial reference, the torques the log must give, and
// what ends the trial. TrialRunner::reference builds it; score_executed_trial (executed_trial.hpp)
// scores a log against it.
#include "wbtune/scenario/trial_scoring.hpp"
#include "wbtune/trajectory/waypoint_trajectory.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wbtune::scenario {

// A task whose point follows waypoints: reference(t) = origin + trajectory(t).
struct DrivenReference {
  std::string name;
  std::string frame;                             // the robot frame that carries the point
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // the point in that frame
  std::vector<int> axes;                         // the world axes the task controls
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  trajectory::WaypointTrajectory trajectory;
  bool optimised = false;     // its waypoints carry omega; it is scored
  bool decides_goal = false;  // success is its point within the goal tolerance

  // World position, velocity and acceleration of the reference at trial time t: the very
  // numbers wbtune's own controller is given at that time.
  trajectory::TrajectorySample sample(double t) const;
  Eigen::Vector3d goal() const;  // the last waypoint, world
};

// A task of the controller that holds the reference it had at the initial state.
struct HeldTask {
  std::string name;
  std::string type;
};

struct TrialReference {
  Eigen::VectorXd omega;
  std::vector<std::string> omega_names, omega_units;
  std::vector<DrivenReference> driven;
  std::vector<HeldTask> held;
  std::vector<std::string> torque_joints;  // the actuated joints, in the log's tau_ column order
  ScoringGeometry geometry;
  double control_period = 0.0;  // s
  double time_limit = 0.0;      // s of trial time
  double goal_tolerance = 0.0;  // m
  double fall_height = 0.0;     // m (floating base)
  double fall_tilt = 0.0;       // rad (floating base)
  bool floating_base = false;
  // Where wbtune's own simulation starts the trial: the scene file, its qpos (names as in the
  // qpos log: trial_log.hpp qpos_names) and its mocap bodies' positions, after the
  // disturbances have placed what they place (an obstacle). Changes a disturbance makes to the
  // model itself (a payload's mass, model errors, actuator faults) are not in it: on a robot the
  // disturbance is the real one.
  std::string scene_file;
  std::vector<std::string> qpos_names;
  std::vector<double> start_qpos;
  std::vector<std::pair<std::string, Eigen::Vector3d>> start_mocap;  // body name, world position
  // The mocap bodies' positions at every control time (row k: control_times()[k]; columns x, y,
  // z of each start_mocap body in turn), as the disturbances move them (an obstacle that comes
  // in): a program with a scene of its own moves them so, a robot meets the real ones.
  Eigen::MatrixXd mocap_series;

  const DrivenReference& scored() const;
  const DrivenReference& goal_task() const;
  // The control times 0, T, 2T, ... up to the time limit at which a program samples the references.
  std::vector<double> control_times() const;
};

}  // namespace wbtune::scenario
