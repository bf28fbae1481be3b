#pragma once
// The statistics that tell optimisers apart in the sample-efficiency benchmark, as pure
// functions over plain vectors (no simulation, no files), so they are tested on hand-made runs:
//   - a 95 % Wilson score interval of a success rate;
//   - aRT, COCO's average running time: the optimisation trials of all runs, each counted until
//     its first success or, without one, its whole budget, divided by the number of successful
//     runs (+infinity without any);
//   - percentile bootstrap intervals of aRT and of the censored median (run_statistics.hpp),
//     resampling runs with replacement from a fixed seed (bo::Random), so they are reproducible;
//   - the same bootstrap's band of the runtime ECDF (the fraction of runs that succeeded within
//     k trials, k = 0..budget);
//   - failed trials of a run by kind (fall, QP failure, other), before its first success and
//     over the whole run, nominal trial 0 excluded (record/failed_trials.hpp, which a run's
//     summary shares).
// Trials to success are 1-based (1..budget) and +infinity for a run without a success.
// Errors: wbtune::Error for a success count outside [0, runs], a budget or a resample count
// below 1, or a trial to success outside 1..budget.
#include "wbtune/record/benchmark_summary.hpp"
#include "wbtune/record/failed_trials.hpp"
#include "wbtune/record/trial_record.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// The standard normal quantile of 0.975: two-sided 95 % intervals.
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double low = 0.0;
  double high = 0.0;  // +infinity: beyond every budget (a resample without a success)
};

// Wilson score interval of successes/runs; runs >= 1.
Interval wilson_interval(int successes, int runs, double z = kZ95);

// aRT of runs whose trials to success are given (+infinity: none within the budget).
double average_running_time(const std::vector<double>& trials_to_success, int budget);

struct BootstrapIntervals {
  Interval average_running_time;
  Interval median_trials_to_success;
};

// Percentile bootstrap (2.5 % and 97.5 % type-7 quantiles of the resampled statistics) of aRT
// and of the censored median, from `resamples` resamples of the runs drawn with bo::Random(seed).
// At least one run.
BootstrapIntervals bootstrap_intervals(const std::vector<double>& trials_to_success, int budget, int resamples,
                                       std::uint64_t seed);

// The percentile band (2.5 % and 97.5 % type-7 quantiles) of the fraction of runs with a success
// within k trials, one interval per k = 0..budget, over the resamples bootstrap_intervals draws
// for the same seed (the same runs, in the same order). All runs alike: every bound is the point.
std::vector<Interval> bootstrap_success_rate_band(const std::vector<double>& trials_to_success, int budget, int resamples,
                                                  std::uint64_t seed);

// The percentile bootstrap interval (2.5 % and 97.5 % type-7 quantiles) of the median of any
// values (regrets, say), from `resamples` resamples drawn with bo::Random(seed). At least one value.
Interval bootstrap_median_interval(const std::vector<double>& values, int resamples, std::uint64_t seed);

// A stable seed for an optimiser's resampling: FNV-1a of the name, mixed with the sweep's seed.
std::uint64_t bootstrap_seed(std::uint64_t sweep_seed, const std::string& optimizer);

// Failed trials by kind: record/failed_trials.hpp, shared with a run's summary.
using record::count_failed_trials;
using record::RunFailedTrials;
using record::trial_failure;
using record::TrialFailure;
using FailedTrials = record::FailedTrialCounts;

}  // namespace wbtune::evaluation
