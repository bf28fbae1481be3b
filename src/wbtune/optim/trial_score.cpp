#include "wbtune/optim/trial_score.hpp"

#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

}  // namespace wbtune::optim
