#include "wbtune/optim/trial_score.hpp"

#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace wbtune::optim {

TrialScore score_trial(scenario::TrialOutcome& outcome, cost::CostNormaliser& normaliser, double failure_cost) {
  TrialScore s;
  if (outcome.sums.steps < 1 || !(outcome.sums.duration > 0.0)) {
    // Eq. 11 averages over the trial's duration: a trial that ended at its first control step
    // (it fell at once, its time limit is shorter than a control period) has no cost. It is a
    // failed trial scored at the failure cost, and it sets no first-trial scalings.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.cost.tracking = s.cost.goal = s.cost.energy = s.cost.max_energy = s.cost.total = s.cost.normalised = nan;
    s.cost.scalings = normaliser.has_scalings() ? normaliser.scalings() : cost::CostScalings{nan, nan};
    s.objective = failure_cost;
    outcome.success = false;
    const std::string why = "too_short: the trial ended at its first control step (" + std::to_string(outcome.sums.steps) +
                            " steps over " + number_text(outcome.sums.duration) + " s), so it has no cost (eq. 11)";
    outcome.failure = outcome.failure.empty() ? why : why + "; " + outcome.failure;
    return s;
  }
  s.cost = normaliser.score(outcome.sums);
  s.objective = s.cost.normalised;
  if (!std::isfinite(s.objective)) {
    s.objective = failure_cost;
    outcome.success = false;
    if (outcome.failure.empty()) outcome.failure = "non_finite_cost: the trial's cost is not a finite number";
  }
  if (!outcome.failure.empty()) s.objective = std::max(s.objective, failure_cost);
  return s;
}

namespace {

std::optional<double> finite(double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; }

}  // namespace

record::TrialRecord make_trial_record(int index, const scenario::TrialOutcome& outcome, const TrialScore& score,
                                      const std::vector<std::string>& omega_names) {
  record::TrialRecord r;
  r.trial = index;
  r.omega.assign(outcome.omega.data(), outcome.omega.data() + outcome.omega.size());
  r.omega_names = omega_names;
  r.cost.tracking = finite(score.cost.tracking);
  r.cost.goal = finite(score.cost.goal);
  r.cost.energy = finite(score.cost.energy);
  r.cost.j_T = finite(score.cost.total);
  r.cost.j_T_normalised = finite(score.cost.normalised);
  r.cost.objective = score.objective;
  r.success = outcome.success;
  r.goal_error_m = finite(outcome.goal_error);
  // Of the scored task; unknown for a trial that ended before its first control step.
  if (outcome.sums.steps > 0) r.closest_goal_error_m = finite(std::sqrt(outcome.sums.min_goal_error_sq));
  r.goal_m = std::array<double, 3>{outcome.goal.x(), outcome.goal.y(), outcome.goal.z()};
  r.fell = outcome.fell;
  if (!outcome.failure.empty()) r.failure = outcome.failure;
  r.degraded_control_steps = outcome.degraded_steps;
  r.sim_s = outcome.sim_time;
  r.rollout_wall_s = outcome.wall_time;
  r.cost_scalings.first_trial_max_energy = finite(score.cost.scalings.first_trial_max_energy);
  r.cost_scalings.first_trial_total = finite(score.cost.scalings.first_trial_total);
  return r;
}

}  // namespace wbtune::optim
