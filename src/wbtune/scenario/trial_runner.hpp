#pragma once
// Runs one trial of a scenario for a given omega: builds the controller and the simulation
// from the scenario, drives the task references from the waypoint trajectories, places the
// disturbances, scores the execution (cost/) and decides success. Every trial starts from the
// same scene keyframe, so the same omega always gives the same trial.
#include "wbtune/cost/cost_accumulator.hpp"
#include "wbtune/model/robot_model.hpp"
#include "wbtune/scenario/fault_injection.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/simulation/scene.hpp"
#include "wbtune/trajectory/optimisable_trajectory.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wbtune::scenario {

struct TrialOutcome {
  Eigen::VectorXd omega;
  cost::CostSums sums;        // raw component sums (energy unscaled)
  bool success = false;       // goal reached within tolerance, nothing failed, every QP solved
  double goal_error = 0.0;    // m: distance of the task point to the goal at the end
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  // world: the last waypoint of that task
  bool fell = false;
  // Empty, or why the trial failed: the simulator's status when it ended the trial (fall,
  // MuJoCo warning, non-finite state, controller exception), else "qp_failure" when the
  // controller had to leave its full QP (e.g. infeasible) at some step.
  std::string failure;
  double sim_time = 0.0;      // s simulated
  double wall_time = 0.0;     // s of wall clock for the rollout
  int degraded_steps = 0;     // control steps that used a controller fallback
  // A stop was requested (common/stop_request.hpp): the trial ended at the control period
  // under way and is no result (not scored, not a success, nothing to log).
  bool interrupted = false;
};

// Where to stream a trial's time series (empty = not written); see report/ for the columns.
struct TrialLogFiles {
  std::string series_csv;
  std::string qpos_csv;
};

class TrialRunner {
 public:
  explicit TrialRunner(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  const model::RobotModel& robot() const { return robot_; }
  // The optimised task's trajectory with the optimisation waypoints inserted and omega selected.
  const trajectory::OptimisableTrajectory& default_trajectory() const { return default_trajectory_; }
  Eigen::VectorXd default_omega() const { return default_trajectory_.omega(); }
  const trajectory::SearchBounds& bounds() const { return default_trajectory_.bounds(); }
  Eigen::VectorXd grid_steps() const;
  std::vector<std::string> variable_names() const;
  std::vector<std::string> variable_units() const;

  // Throws Error for an omega of the wrong size, outside the bounds or with unordered times;
  // a failing simulation is an outcome, not an exception. `fault` is the tests' seam.
  TrialOutcome run(const Eigen::VectorXd& omega, const TrialLogFiles& logs = {}, const FaultInjection& fault = {}) const;

 private:
  Scenario scenario_;
  model::RobotModel robot_;
  simulation::Scene scene_;  // compiled once; each trial simulates a copy
  trajectory::OptimisableTrajectory default_trajectory_;
};

// The trajectory of a task spec in trial coordinates (relative to the task's start point unless
// the spec says world), with the spec's times or times from its maximum velocity.
trajectory::WaypointTrajectory make_trajectory(const TrajectorySpec& spec, const std::string& task_name);

}  // namespace wbtune::scenario
