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

double goal_distance(const ScoringGeometry& geometry, const Eigen::Vector3d& goal_actual) {
  return select_axes(geometry.goal - goal_actual, geometry.goal_axes).norm();
}

ScoringGeometry scoring_geometry(const TrialTasks& tasks) {
  ScoringGeometry g;
  g.scored_axes = tasks.scored().task->axes();
  g.scored_goal = tasks.scored().goal();
  g.goal_time = tasks.scored().trajectory.end_time();
  g.goal_axes = tasks.goal_task().task->axes();
  g.goal = tasks.goal_task().goal();
  return g;
}

TrialScoring::TrialScoring(const Scenario& s, ScoringGeometry geometry)
    : scenario_(s), geometry_(std::move(geometry)), accumulator_(geometry_.goal_time, s.cost.goal_error) {}

void TrialScoring::add_step(const ScoredStep& step) {
  if (step.degraded && degraded_steps_++ == 0)
    first_degraded_ = "first at t = " + number_text(step.t) + " s: " + std::string(step.why_degraded);
  const std::vector<int>& axes = geometry_.scored_axes;
  accumulator_.add_step(step.t, select_axes(step.reference, axes), select_axes(step.actual, axes),
                        select_axes(geometry_.scored_goal, axes), *step.tau);
  goal_error_ = goal_distance(geometry_, step.goal_actual);
  last_time_ = step.t;
}

void TrialScoring::add_step(double t, const control::ControlOutput& c, const TrialTasks& tasks) {
  const control::PositionTask& scored = *tasks.scored().task;
  add_step({t, scored.reference_position(), scored.position(), tasks.goal_task().task->position(), &c.tau,
            c.mode != control::ControlMode::Optimal, c.message});
}

bool TrialScoring::goal_reached() const {
  // A trial lasts at least one control period, so that eq. 11's time average exists even when
  // the goal is within tolerance from the start.
  return goal_error_ <= scenario_.termination.goal_tolerance && accumulator_.sums().duration > 0.0;
}

void TrialScoring::finish(const std::string& ended_by, bool fell, TrialOutcome& outcome) const {
  outcome.sums = accumulator_.sums();
  outcome.goal = geometry_.goal;
  outcome.goal_error = goal_error_;
  outcome.sim_time = last_time_;
  outcome.degraded_steps = degraded_steps_;
  if (!ended_by.empty()) {
    outcome.failure = ended_by;
    outcome.fell = fell;
  } else if (degraded_steps_ > 0) {
    // The softened QP (or the safe fallback) broke a hard constraint of the task — a joint
    // limit, a contact — to keep going: the execution goes on to be scored, but it cannot
    // count as a success. Measured: the shipped scenarios' successful trials never need it.
    outcome.failure = "qp_failure: the controller could not solve its full QP at " + std::to_string(degraded_steps_) + " of " +
                      std::to_string(outcome.sums.steps) + " control steps, " + first_degraded_;
  }
  outcome.success = goal_reached() && outcome.failure.empty() && !outcome.interrupted;
}

std::string simulator_end(const simulation::StepReport& last, const mjData& scene_data) {
  if (last.status == simulation::StepStatus::Ok) return {};
  std::string text = simulation::to_string(last.status) + (last.message.empty() ? "" : ": " + last.message);
  if (last.status == simulation::StepStatus::MujocoWarning) text += mujoco_warnings(scene_data);
  return text;
}

}  // namespace wbtune::scenario
