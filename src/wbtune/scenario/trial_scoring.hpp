#pragma once
// The scoring step of a trial: per control step, the paper's cost components of the optimised
// task (cost/cost_accumulator.hpp) on its controlled axes, the goal error of the task that
// decides success, and the steps where the controller left its full QP; at the end, success
// and the reason for a failure. Success: the goal within tolerance after at least one control
// period, the trial not ended by the simulator (or, for a trial another program ran, by a fall
// it reported), and every QP solved in full. The same scoring serves wbtune's own rollouts
// (trial_runner.hpp) and the logs of trials that other programs ran (executed_trial.hpp): a
// step is the same numbers either way, so the same trial scores the same bits.
#include "wbtune/cost/cost_accumulator.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/trial_outcome.hpp"
#include "wbtune/scenario/trial_tasks.hpp"
#include "wbtune/simulation/simulator.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace wbtune::scenario {

// What scoring needs of a trial's tasks: the optimised (scored) task's controlled axes, its
// last waypoint and its trajectory's end time t_n; the goal task's axes and last waypoint.
struct ScoringGeometry {
  std::vector<int> scored_axes;
  Eigen::Vector3d scored_goal = Eigen::Vector3d::Zero();
  double goal_time = 0.0;
  std::vector<int> goal_axes;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
};
ScoringGeometry scoring_geometry(const TrialTasks& tasks);

// One control step as scoring sees it (all points in world coordinates).
struct ScoredStep {
  double t = 0.0;                    // trial clock (s)
  Eigen::Vector3d reference;         // the scored task's reference
  Eigen::Vector3d actual;            // the scored task's point
  Eigen::Vector3d goal_actual;       // the goal task's point
  const Eigen::VectorXd* tau = nullptr;  // every joint torque of the step (not null)
  bool degraded = false;             // the controller left its full QP at this step
  std::string_view why_degraded;     // its words for it (may be empty; read during add_step only)
};

// The goal task's distance to its goal on its controlled axes (m): what decides success.
double goal_distance(const ScoringGeometry& geometry, const Eigen::Vector3d& goal_actual);

class TrialScoring {
 public:
  TrialScoring(const Scenario& s, ScoringGeometry geometry);

  void add_step(const ScoredStep& step);
  // One control step of wbtune's own rollout at trial time t with the command that was held.
  void add_step(double t, const control::ControlOutput& control, const TrialTasks& tasks);
  bool goal_reached() const;
  double goal_error() const { return goal_error_; }

  // Fills the outcome's sums, goal, goal error, failure and success from the scored steps and
  // how the trial ended: `ended_by` is empty when it ended normally (goal reached or time up),
  // else why it was ended (a fall, a simulator failure); `fell` marks a fall.
  void finish(const std::string& ended_by, bool fell, TrialOutcome& outcome) const;

 private:
  const Scenario& scenario_;
  ScoringGeometry geometry_;
  cost::CostAccumulator accumulator_;
  double goal_error_ = 0.0;
  double last_time_ = 0.0;
  int degraded_steps_ = 0;
  std::string first_degraded_;  // when and why the controller first left its full QP
};

// Why the simulator ended a trial, from its last report: empty when it did not (status ok),
// else the status, its message and MuJoCo's own words for its warnings.
std::string simulator_end(const simulation::StepReport& last, const mjData& scene_data);

}  // namespace wbtune::scenario
