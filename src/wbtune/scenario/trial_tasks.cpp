#include "wbtune/scenario/trial_tasks.hpp"

#include "wbtune/trajectory/waypoint_timing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wbtune::scenario {

namespace {

// Weight factor of WeightModulation at trial time t.
double modulation_factor(const WeightModulation& m, const trajectory::WaypointTrajectory& traj, double t) {
  const Eigen::VectorXd& times = traj.times();
  if (t <= times(0) || t >= times(times.size() - 1)) return 1.0;
  Eigen::Index k = 0;
  while (t > times(k + 1)) ++k;
  const double s = (t - times(k)) / (times(k + 1) - times(k));
  const double bump = std::sin(std::numbers::pi * s);
  return 1.0 - (1.0 - m.min) * bump * bump;
}

}  // namespace

trajectory::WaypointTrajectory make_trajectory(const TrajectorySpec& spec, const std::string& task_name) {
  try {
    Eigen::VectorXd times = spec.times.size() ? spec.times : trajectory::times_from_max_speed(spec.points, spec.max_velocity);
    return trajectory::WaypointTrajectory(times, spec.points, {"x", "y", "z"});
  } catch (const Error& e) {
    throw Error("task '" + task_name + "' trajectory: " + e.what());
  }
}

Eigen::Vector3d DrivenTask::goal() const { return origin + Eigen::Vector3d(trajectory.points().bottomRows(1).transpose()); }

TrialTasks::TrialTasks(const Scenario& s, TaskBuildContext& context, const trajectory::WaypointTrajectory& optimised) {
  for (const TaskSpec& spec : s.tasks) {
    try {
      const BuiltTask built = spec.definition->add_to(spec, context);
      if (!spec.trajectory) continue;
      const Eigen::Vector3d start = built.point->reference_position();
      const bool is_optimised = spec.name == s.optimisation.task;
      driven_.push_back({built.point, &spec, is_optimised ? optimised : make_trajectory(*spec.trajectory, spec.name),
                         spec.trajectory->absolute ? Eigen::Vector3d::Zero() : start, built.point->weights()});
    } catch (const Error& e) {
      throw Error(s.file + ": tasks." + spec.name + ": " + e.what());
    }
  }
  // Pointers into `driven_` are taken only once it stops growing.
  for (const DrivenTask& d : driven_) {
    if (d.spec->name == s.optimisation.task) scored_ = &d;
    if (d.spec->name == s.termination.task) goal_task_ = &d;
    starts_[d.spec->name] = d.origin;
  }
  if (!scored_ || !goal_task_) throw Error(s.file + ": the optimised or the goal task follows no trajectory");
}

void TrialTasks::drive(double t) {
  for (DrivenTask& d : driven_) {
    const trajectory::TrajectorySample ref = d.trajectory.sample(t);
    d.task->set_reference(d.origin + ref.position, ref.velocity, ref.acceleration);
    if (!d.spec->weight_modulation) continue;
    const WeightModulation& m = *d.spec->weight_modulation;
    const auto& axes = d.task->axes();
    const Eigen::Index row = std::find(axes.begin(), axes.end(), m.axis) - axes.begin();
    if (row < static_cast<Eigen::Index>(axes.size()))
      d.task->set_axis_weight(m.axis, d.base_weights(row) * modulation_factor(m, d.trajectory, t));
  }
}

}  // namespace wbtune::scenario
