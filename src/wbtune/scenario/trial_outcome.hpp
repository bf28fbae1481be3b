#pragma once
// What one trial produced: its omega, the raw cost sums, success, the goal error and why it
// failed. Scored by TrialScoring (trial_scoring.hpp); logged by optim/ and read back by report/.
#include "wbtune/cost/cost_accumulator.hpp"

#include <Eigen/Core>

#include <string>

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

}  // namespace wbtune::scenario
