#include "wbtune/optim/trial_score.hpp"

#include <algorithm>
#include <cmath>

namespace wbtune::optim {

TrialScore score_trial(scenario::TrialOutcome& outcome, cost::CostNormaliser& normaliser, double failure_cost) {
  TrialScore s;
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
