#pragma once
// Per-trial running sums of the paper's component costs (eqs. 7-9), fed once per control step:
//   tracking(t) = ||eps(t)||^2                       eps = task reference - actual   (eq. 7)
//   goal(t)     = gamma(t) ||eps_goal(t)||^2         eps_goal = final waypoint - actual,
//                 gamma(t) = (t / t_n)^10, t_n = last waypoint time                  (eq. 8)
//   energy(t)   = ||tau(t)||^2                       all joint torques, unscaled     (eq. 9)
// t is the trial clock: 0 when the trajectory starts (gamma and eq. 11 both assume it).
// The accumulator keeps two sums of every component, so either time average of eq. 11 can be
// formed afterwards (cost_normaliser.hpp):
//   plain sums      S   = sum_k j(t_k)                     (the paper's eq. 11 numerator)
//   weighted sums   S_dt = sum_k j(t_k) (t_k - t_{k-1}),  t_{-1} = 0   (a Riemann sum of the
//                   integral over [0, t_e], independent of the control rate)
// and the largest instantaneous energy (eq. 10 needs it from the first trial).
// Energy is stored unscaled: eq. 10 divides by a constant, which is applied to the sums once
// the first trial's maximum is known.
// Goal error, two choices:
//   instantaneous    ||eps_goal(t)||^2, eq. 8 as published (the default);
//   closest_so_far   min over s <= t of ||eps_goal(s)||^2. When the trial runs on long after t_n
//                    (gamma grows as t^10), eq. 8 is dominated by the final static error, so every
//                    failed trial that settles at the same place costs the same whatever its
//                    path; the running minimum keeps how close the hand came, which is what
//                    tells one failure from a near success.
#include <Eigen/Core>

namespace wbtune::cost {

enum class GoalError { Instantaneous, ClosestSoFar };

struct CostSums {
  int steps = 0;
  double duration = 0.0;  // t_e: the time of the last step on the trial clock (s)
  double tracking = 0.0, goal = 0.0, energy = 0.0;                    // plain sums
  double tracking_dt = 0.0, goal_dt = 0.0, energy_dt = 0.0;           // time-weighted sums
  double max_energy = 0.0;  // max_k ||tau(t_k)||^2
  double min_goal_error_sq = 0.0;  // min_k ||eps_goal(t_k)||^2 (m^2); meaningful once steps > 0
};

class CostAccumulator {
 public:
  // goal_time: t_n, the trajectory's last waypoint time, > 0. Throws wbtune::Error otherwise.
  explicit CostAccumulator(double goal_time, GoalError goal_error = GoalError::Instantaneous);

  // One control step: t >= 0 and after the previous step; reference, actual and goal of
  // one size (the task's coordinates), tau any size (all joint torques); all finite.
  // Throws wbtune::Error naming the offending argument, entry and value.
  void add_step(double t, const Eigen::VectorXd& reference, const Eigen::VectorXd& actual,
                const Eigen::VectorXd& goal, const Eigen::VectorXd& tau);
  // The same with the errors already formed (e.g. orientation errors in the tangent space).
  void add_errors(double t, const Eigen::VectorXd& tracking_error, const Eigen::VectorXd& goal_error,
                  const Eigen::VectorXd& tau);

  // gamma(t) = (t / t_n)^10: 1 at t_n, tiny before, growing fast after.
  double goal_weight(double t) const;
  double goal_time() const { return goal_time_; }
  const CostSums& sums() const { return sums_; }

 private:
  double goal_time_;
  GoalError goal_error_;
  CostSums sums_;
};

}  // namespace wbtune::cost
