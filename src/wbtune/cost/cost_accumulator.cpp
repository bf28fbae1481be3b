#include "wbtune/cost/cost_accumulator.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace wbtune::cost {
namespace {

void require_finite(const Eigen::VectorXd& v, const char* what, double t) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw Error(std::string("cost: ") + what + " entry " + std::to_string(i) + " is " + number_text(v(i)) +
                  " at t = " + number_text(t) + " s, expected a finite number");
    }
  }
}

}  // namespace

CostAccumulator::CostAccumulator(double goal_time, GoalError goal_error) : goal_time_(goal_time), goal_error_(goal_error) {
  if (!std::isfinite(goal_time) || !(goal_time > 0.0)) {
    throw Error("cost: goal time t_n (last waypoint time) is " + number_text(goal_time) + " s, expected a finite value > 0");
  }
}

double CostAccumulator::goal_weight(double t) const { return std::pow(t / goal_time_, 10); }

void CostAccumulator::add_step(double t, const Eigen::VectorXd& reference, const Eigen::VectorXd& actual,
                               const Eigen::VectorXd& goal, const Eigen::VectorXd& tau) {
  if (reference.size() != actual.size() || goal.size() != actual.size()) {
    throw Error("cost: reference, actual and goal have sizes " + std::to_string(reference.size()) + ", " +
                std::to_string(actual.size()) + " and " + std::to_string(goal.size()) + " at t = " + number_text(t) +
                " s; expected one size (the task's coordinates)");
  }
  require_finite(reference, "reference", t);
  require_finite(actual, "actual", t);
  require_finite(goal, "goal", t);
  add_errors(t, reference - actual, goal - actual, tau);
}

void CostAccumulator::add_errors(double t, const Eigen::VectorXd& tracking_error, const Eigen::VectorXd& goal_error,
                                 const Eigen::VectorXd& tau) {
  if (!std::isfinite(t) || t < 0.0) {
    throw Error("cost: step time " + number_text(t) + " s, expected a finite time >= 0 on the trial clock");
  }
  if (sums_.steps > 0 && !(t > sums_.duration)) {
    throw Error("cost: step time " + number_text(t) + " s is not after the previous step at " + number_text(sums_.duration) +
                " s; steps must be fed in strictly increasing time");
  }
  require_finite(tracking_error, "tracking error", t);
  require_finite(goal_error, "goal error", t);
  require_finite(tau, "tau", t);

  const double tracking = tracking_error.squaredNorm();
  const double goal_sq = goal_error.squaredNorm();
  sums_.min_goal_error_sq = sums_.steps > 0 ? std::min(sums_.min_goal_error_sq, goal_sq) : goal_sq;
  const double goal = goal_weight(t) * (goal_error_ == GoalError::ClosestSoFar ? sums_.min_goal_error_sq : goal_sq);
  const double energy = tau.squaredNorm();
  const double dt = t - (sums_.steps > 0 ? sums_.duration : 0.0);
  sums_.tracking += tracking;
  sums_.goal += goal;
  sums_.energy += energy;
  sums_.tracking_dt += tracking * dt;
  sums_.goal_dt += goal * dt;
  sums_.energy_dt += energy * dt;
  sums_.max_energy = std::max(sums_.max_energy, energy);
  sums_.duration = t;
  ++sums_.steps;
}

}  // namespace wbtune::cost
