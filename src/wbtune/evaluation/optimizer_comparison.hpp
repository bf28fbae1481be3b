#pragma once
// Which of two optimisers needs fewer trials, measured on the same runs: a run of A and a run of
// B are a pair when they solved the same problem (the same instance, and with --repeats the same
// repeat, so with --reflect the same orientation of the box). Two statistics, as pure functions
// over paired trials to success (+infinity: no success within the budget):
//   - the aRT ratio aRT(A) / aRT(B) (benchmark_statistics.hpp) with a 95 % paired percentile
//     bootstrap interval: the pairs are resampled with replacement (both optimisers' runs of a
//     pair stay together) from a fixed seed; 0 when only A succeeded, +infinity when only B did;
//     undefined when neither did, and a resample in which neither succeeded is left out of the
//     interval (counted in undefined_resamples);
//   - an exact two-sided sign test on the pairs: A wins a pair with fewer trials to success, ties
//     (the same count, or both without success) are left out; p = P(a split at least this
//     uneven | both equally likely to win).
// Printed as "A needs x× the trials of B [low, high]".
// Errors: wbtune::Error for paired vectors of different lengths, no pairs, a resample count
// below 1, or a trial to success outside 1..budget.
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/record/benchmark_summary.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// Trials to success of the runs both optimisers made without an error, pair by pair, in
// (instance, repeat) order.
struct PairedRuns {
  std::vector<double> a, b;
};
PairedRuns paired_runs(const std::vector<BenchmarkRun>& a, const std::vector<BenchmarkRun>& b);

// Two-sided exact sign-test p-value for `wins` against `losses` (ties left out); 1 without any.
double sign_test_p(int wins, int losses);

record::OptimizerComparison compare_optimizers(const std::string& a, const std::string& b, const PairedRuns& runs,
                                               int budget, int resamples, std::uint64_t seed);

// "A needs 0.45× the trials of B [0.21, 0.93] (aRT ratio over 10 paired runs, ...)".
std::string comparison_sentence(const record::OptimizerComparison& c);

}  // namespace wbtune::evaluation
