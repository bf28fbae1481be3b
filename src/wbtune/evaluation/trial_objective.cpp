#include "wbtune/evaluation/trial_objective.hpp"

#include <algorithm>

namespace wbtune::evaluation {

double trial_objective(const scenario::TrialOutcome& outcome, cost::CostNormaliser& normaliser, double failure_cost) {
  const double normalised = normaliser.score(outcome.sums).normalised;
  return outcome.failure.empty() ? normalised : std::max(normalised, failure_cost);
}

}  // namespace wbtune::evaluation
