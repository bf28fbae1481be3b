#pragma once
// What an optimiser sees of a trial: the normalised task-quality cost j_T / J_1 (paper eq. 12,
// J_1 from the nominal trial, which is scored first), raised to at least the scenario's
// failure cost for a trial that ended abnormally (fall, instability). The same rule as
// optim/task_optimization.cpp, so benchmark runs and `wbtune optimize` score alike.
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/scenario/trial_runner.hpp"

namespace wbtune::evaluation {

double trial_objective(const scenario::TrialOutcome& outcome, cost::CostNormaliser& normaliser, double failure_cost);

}  // namespace wbtune::evaluation
