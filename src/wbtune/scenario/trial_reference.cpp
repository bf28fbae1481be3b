#include "wbtune/scenario/trial_reference.hpp"

#include "wbtune/common/error.hpp"

#include <algorithm>
#include <cmath>

namespace wbtune::scenario {

trajectory::TrajectorySample DrivenReference::sample(double t) const {
  trajectory::TrajectorySample s = trajectory.sample(t);
  // The same expression as TrialTasks::drive, so the position is the controller's to the bit.
  const Eigen::Vector3d position = origin + s.position;
  s.position = position;
  return s;
}

Eigen::Vector3d DrivenReference::goal() const { return origin + Eigen::Vector3d(trajectory.points().bottomRows(1).transpose()); }

namespace {

const DrivenReference& find_driven(const std::vector<DrivenReference>& driven, bool DrivenReference::*flag, const char* what) {
  const auto it = std::find_if(driven.begin(), driven.end(), [&](const DrivenReference& d) { return d.*flag; });
  if (it == driven.end()) throw Error(std::string("trial reference: no ") + what + " task");
  return *it;
}

}  // namespace

const DrivenReference& TrialReference::scored() const { return find_driven(driven, &DrivenReference::optimised, "optimised"); }
const DrivenReference& TrialReference::goal_task() const { return find_driven(driven, &DrivenReference::decides_goal, "goal"); }

std::vector<double> TrialReference::control_times() const {
  std::vector<double> times;
  const long steps = std::lround(std::floor(time_limit / control_period + 1e-9));
  for (long k = 0; k <= steps; ++k) times.push_back(static_cast<double>(k) * control_period);
  return times;
}

}  // namespace wbtune::scenario
