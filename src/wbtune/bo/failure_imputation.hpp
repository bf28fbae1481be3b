#pragma once
// What the GP is told about a failed trial (a fall, an unstable or infeasible rollout: the
// caller flags it in BayesianOptimizer::observe). Its cost is an arbitrary penalty chosen by
// the user (the scenario's failure_cost); fitted as is, a penalty far above the successful
// costs dominates the standardised outputs, flattens everything else and distorts the length
// scales and the mean. The rules:
//   none          - the cost as given (the paper's treatment: failure_cost enters the GP);
//   worst_success - every failed trial gets the worst (highest) cost among the trials that
//                   did not fail, recomputed as samples arrive; while every trial so far has
//                   failed, the costs are kept as given. The failure region then looks like
//                   the worst region seen, never worse, so the value of failure_cost no
//                   longer matters to the model. This is the "worst observed value"
//                   imputation for missing or failed evaluations described by Forrester,
//                   Sobester and Keane, "Optimization with missing data", Proc. R. Soc. A
//                   462 (2006) 935-945 (section 3; they also penalise the GP prediction).
#include <string>
#include <vector>

namespace wbtune::bo {

enum class FailureImputation { none, worst_success };

std::string to_string(FailureImputation rule);
// Throws wbtune::Error naming the value for an unknown name.
FailureImputation failure_imputation_from_string(const std::string& name);

// The costs the GP fits: `costs` with failed entries replaced per `rule`. Throws
// wbtune::Error when the two vectors differ in length.
std::vector<double> imputed_costs(const std::vector<double>& costs, const std::vector<bool>& failed, FailureImputation rule);

}  // namespace wbtune::bo
