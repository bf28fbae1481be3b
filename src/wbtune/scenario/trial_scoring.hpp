#pragma once
// The scoring step of a trial: per control step, the paper's cost components of the optimised
// task (cost/cost_accumulator.hpp) on its controlled axes, the goal error of the task that
// decides success, and the steps where the controller left its full QP; at the end, success
// and the reason for a failure. Success: the goal within tolerance after at least one control
// period, the trial not ended by the simulator, and every QP solved in full.
#include "wbtune/cost/cost_accumulator.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/trial_outcome.hpp"
#include "wbtune/scenario/trial_tasks.hpp"
#include "wbtune/simulation/simulator.hpp"

#include <string>

namespace wbtune::scenario {

class TrialScoring {
 public:
  TrialScoring(const Scenario& s, const TrialTasks& tasks);

  // One control step at trial time t with the command that was held.
  void add_step(double t, const control::ControlOutput& control);
  bool goal_reached() const;
  double goal_error() const { return goal_error_; }

  // Fills the outcome's sums, goal, goal error, failure and success from the scored steps and
  // the simulator's last report (the status that ended the trial).
  void finish(const simulation::StepReport& last, const mjData& scene_data, TrialOutcome& outcome) const;

 private:
  const Scenario& scenario_;
  const TrialTasks& tasks_;
  Eigen::Vector3d goal_, scored_goal_;
  cost::CostAccumulator accumulator_;
  double goal_error_ = 0.0;
  double last_time_ = 0.0;
  int degraded_steps_ = 0;
  std::string first_degraded_;  // when and why the controller first left its full QP
};

}  // namespace wbtune::scenario
