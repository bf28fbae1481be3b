#pragma once
// Sample-efficiency statistics of one optimiser over the benchmark instances.
// Trials to success are right-censored at the budget: a run without a success counts as
// "more than the budget" (+infinity), so the median and quartiles are taken over ALL runs and
// a quantile that falls on such runs is "> budget" (reported as null in JSON). Quantiles
// interpolate linearly between order statistics (the usual type-7 definition). Also the
// success rate's Wilson interval, aRT and the median with bootstrap intervals, the bootstrap
// band of the success rate after k trials, and the failed trials per run
// (benchmark_statistics.hpp).
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/record/benchmark_summary.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// Quantile q in [0, 1] of values that may hold +infinity; infinity when it falls on or
// between infinite values. Throws wbtune::Error for no values.
double censored_quantile(std::vector<double> values, double q);

// The statistics of one optimiser; their JSON form, results.NAME of summary.json, is
// record/benchmark_summary.hpp's.
using record::OptimizerStatistics;

// Resamples of the bootstrap intervals by default (at least 1000 are asked for).
inline constexpr int kBootstrapResamples = 2000;

// runs: this optimiser's runs (any order), all with the same budget. Without any run (no valid
// instance) the rates are 0 and the quantiles, aRT and intervals empty; its JSON form then has
// success_rate null. The interval, aRT and failed-trial statistics are benchmark_statistics.hpp's;
// the bootstrap draws its `resamples` resamples from bo::Random(seed).
OptimizerStatistics summarise_runs(const std::string& optimizer, const std::vector<BenchmarkRun>& runs, int budget,
                                   std::uint64_t seed, int resamples = kBootstrapResamples);

}  // namespace wbtune::evaluation
