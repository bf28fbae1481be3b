#include "wbtune/evaluation/run_statistics.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/benchmark_statistics.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbtune::evaluation {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::optional<double> finite_or_none(double x) {
  if (std::isinf(x)) return std::nullopt;
  return x;
}

record::ConfidenceInterval finite_or_none(const Interval& i) { return {finite_or_none(i.low), finite_or_none(i.high)}; }

void add_to(FailedTrials& total, const FailedTrials& run) {
  total.falls += run.falls;
  total.qp_failures += run.qp_failures;
  total.other_failures += run.other_failures;
}

// The Wilson interval, aRT and the bootstrap intervals, from the trials to success of s's runs.
void add_intervals(OptimizerStatistics& s, const std::vector<double>& to_success, int budget, std::uint64_t seed,
                   int resamples) {
  const Interval rate = wilson_interval(s.successes, s.runs);
  s.success_rate_interval = {rate.low, rate.high};
  s.average_running_time = finite_or_none(average_running_time(to_success, budget));
  const BootstrapIntervals b = bootstrap_intervals(to_success, budget, resamples, seed);
  s.average_running_time_interval = finite_or_none(b.average_running_time);
  s.median_trials_to_success_interval = finite_or_none(b.median_trials_to_success);
  for (const Interval& k : bootstrap_success_rate_band(to_success, budget, resamples, seed)) {
    s.success_rate_after_low.push_back(k.low);
    s.success_rate_after_high.push_back(k.high);
  }
}

}  // namespace

double censored_quantile(std::vector<double> values, double q) {
  if (values.empty()) throw Error("quantile of no values");
  if (!(q >= 0.0 && q <= 1.0)) throw Error("quantile level " + number_text(q) + " is outside [0, 1]");
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const auto hi = static_cast<std::size_t>(std::ceil(h));
  if (lo == hi || values[lo] == values[hi]) return values[lo];
  if (std::isinf(values[hi])) return kInfinity;  // strictly between a finite and an infinite value
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

OptimizerStatistics summarise_runs(const std::string& optimizer, const std::vector<BenchmarkRun>& runs, int budget,
                                   std::uint64_t seed, int resamples) {
  OptimizerStatistics s;
  s.optimizer = optimizer;
  s.bootstrap_resamples = resamples;
  s.bootstrap_seed = seed;
  std::vector<double> to_success, among_successes, walls;
  std::vector<std::vector<double>> best_after(static_cast<std::size_t>(budget) + 1);
  for (const BenchmarkRun& run : runs) {
    if (!run.error.empty()) {
      ++s.errors;
      continue;
    }
    if (run.budget != budget)
      throw Error("run of " + optimizer + " on instance " + std::to_string(run.instance) + " has budget " +
                  std::to_string(run.budget) + ", expected " + std::to_string(budget));
    ++s.runs;
    walls.push_back(run.wall_s);
    s.wall_s_total += run.wall_s;
    s.trials_total += static_cast<double>(run.trials.size()) - 1.0;
    if (run.trials_to_success) {
      ++s.successes;
      to_success.push_back(*run.trials_to_success);
      among_successes.push_back(*run.trials_to_success);
    } else {
      to_success.push_back(kInfinity);
    }
    const RunFailedTrials failed = count_failed_trials(run.trials, run.trials_to_success);
    add_to(s.failed_before_first_success, failed.before_first_success);
    add_to(s.failed_over_run, failed.over_run);
    const std::vector<double> best = best_objective_after(run);
    for (std::size_t k = 0; k < best.size(); ++k) best_after[k].push_back(best[k]);
  }
  s.success_rate_after.assign(static_cast<std::size_t>(budget) + 1, 0.0);
  if (s.runs == 0) return s;
  s.success_rate = static_cast<double>(s.successes) / s.runs;
  s.median_trials_to_success = finite_or_none(censored_quantile(to_success, 0.5));
  s.q25_trials_to_success = finite_or_none(censored_quantile(to_success, 0.25));
  s.q75_trials_to_success = finite_or_none(censored_quantile(to_success, 0.75));
  if (!among_successes.empty()) s.median_trials_among_successes = censored_quantile(among_successes, 0.5);
  for (std::size_t k = 0; k <= static_cast<std::size_t>(budget); ++k) {
    const auto within = std::count_if(to_success.begin(), to_success.end(), [&](double t) { return t <= static_cast<double>(k); });
    s.success_rate_after[k] = static_cast<double>(within) / s.runs;
    s.median_best_cost_after.push_back(censored_quantile(best_after[k], 0.5));
  }
  s.wall_s_median = censored_quantile(walls, 0.5);
  add_intervals(s, to_success, budget, seed, resamples);
  return s;
}

}  // namespace wbtune::evaluation
