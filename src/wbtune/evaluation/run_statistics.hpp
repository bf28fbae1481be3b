#pragma once
// Sample-efficiency statistics of one optimiser over the benchmark instances.
// Trials to success are right-censored at the budget: a run without a success counts as
// "more than the budget" (+infinity), so the median and quartiles are taken over ALL runs and
// a quantile that falls on such runs is "> budget" (reported as null in JSON). Quantiles
// interpolate linearly between order statistics (the usual type-7 definition).
#include "wbtune/evaluation/benchmark_run.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// Quantile q in [0, 1] of values that may hold +infinity; infinity when it falls on or
// between infinite values. Throws wbtune::Error for no values.
double censored_quantile(std::vector<double> values, double q);

struct OptimizerStatistics {
  std::string optimizer;
  int runs = 0;           // instances it ran on without an error
  int errors = 0;         // runs that could not be carried out (excluded from the rest)
  int successes = 0;
  double success_rate = 0.0;
  std::optional<double> median_trials_to_success;  // nullopt: more than the budget
  std::optional<double> q25_trials_to_success, q75_trials_to_success;
  std::optional<double> median_trials_among_successes;
  std::vector<double> success_rate_after;     // k = 0..budget: fraction of runs with a success within k trials
  std::vector<double> median_best_cost_after; // k = 0..budget: median over runs of the lowest objective in trials 0..k
  double wall_s_total = 0.0;                  // sum over its runs (runs in parallel overlap)
  double wall_s_median = 0.0;                 // per run
  double trials_total = 0.0;                  // optimisation trials run (nominal ones excluded)
};

// runs: this optimiser's runs (any order), all with the same budget. Without any run (no valid
// instance) the rates are 0 and the quantiles empty; to_json then gives success_rate null.
OptimizerStatistics summarise_runs(const std::string& optimizer, const std::vector<BenchmarkRun>& runs, int budget);

nlohmann::json to_json(const OptimizerStatistics& s);

}  // namespace wbtune::evaluation
