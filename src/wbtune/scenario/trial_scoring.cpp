#include "wbtune/scenario/trial_scoring.hpp"

#include "wbtune/common/text.hpp"

namespace wbtune::scenario {

namespace {

Eigen::Vector3d select_axes(const Eigen::Vector3d& v, const std::vector<int>& axes) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int a : axes) out(a) = v(a);
  return out;
}

// MuJoCo's own words for the warnings raised since the trial's reset (the simulator only
// gives their numbers).
std::string mujoco_warnings(const mjData& d) {
  std::string text;
  for (int i = 0; i < mjNWARNING; ++i)
    if (d.warning[i].number > 0) text += std::string(" [") + mju_warningText(i, d.warning[i].lastinfo) + "]";
  return text;
}

}  // namespace

TrialScoring::TrialScoring(const Scenario& s, const TrialTasks& tasks)
    : scenario_(s),
      tasks_(tasks),
      goal_(tasks.goal_task().goal()),
      scored_goal_(tasks.scored().goal()),
      accumulator_(tasks.scored().trajectory.end_time(), s.cost.goal_error) {}

void TrialScoring::add_step(double t, const control::ControlOutput& c) {
  if (c.mode != control::ControlMode::Optimal && degraded_steps_++ == 0)
    first_degraded_ = "first at t = " + number_text(t) + " s: " + c.message;
  const control::PositionTask& scored = *tasks_.scored().task;
  const std::vector<int>& axes = scored.axes();
  accumulator_.add_step(t, select_axes(scored.reference_position(), axes), select_axes(scored.position(), axes),
                        select_axes(scored_goal_, axes), c.tau);
  const control::PositionTask& goal_task = *tasks_.goal_task().task;
  goal_error_ = select_axes(goal_ - goal_task.position(), goal_task.axes()).norm();
  last_time_ = t;
}

bool TrialScoring::goal_reached() const {
  // A trial lasts at least one control period, so that eq. 11's time average exists even when
  // the goal is within tolerance from the start.
  return goal_error_ <= scenario_.termination.goal_tolerance && accumulator_.sums().duration > 0.0;
}

void TrialScoring::finish(const simulation::StepReport& last, const mjData& scene_data, TrialOutcome& outcome) const {
  outcome.sums = accumulator_.sums();
  outcome.goal = goal_;
  outcome.goal_error = goal_error_;
  outcome.sim_time = last_time_;
  outcome.degraded_steps = degraded_steps_;
  if (last.status != simulation::StepStatus::Ok) {
    outcome.failure = simulation::to_string(last.status) + (last.message.empty() ? "" : ": " + last.message);
    outcome.fell = last.status == simulation::StepStatus::Fallen;
    if (last.status == simulation::StepStatus::MujocoWarning) outcome.failure += mujoco_warnings(scene_data);
  } else if (degraded_steps_ > 0) {
    // The softened QP (or the safe fallback) broke a hard constraint of the task — a joint
    // limit, a contact — to keep going: the execution goes on to be scored, but it cannot
    // count as a success. Measured: the shipped scenarios' successful trials never need it.
    outcome.failure = "qp_failure: the controller could not solve its full QP at " + std::to_string(degraded_steps_) + " of " +
                      std::to_string(outcome.sums.steps) + " control steps, " + first_degraded_;
  }
  outcome.success = goal_reached() && outcome.failure.empty() && !outcome.interrupted;
}

}  // namespace wbtune::scenario
