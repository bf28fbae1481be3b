#include "wbtune/evaluation/benchmark_statistics.hpp"

#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/io/file_hash.hpp"
#include "wbtune/evaluation/run_statistics.hpp"
#include "wbtune/evaluation/seed_mix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbtune::evaluation {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void check_trials(const std::vector<double>& trials_to_success, int budget) {
  if (budget < 1) throw Error("benchmark statistics: budget " + std::to_string(budget) + " is below 1");
  for (const double t : trials_to_success)
    if (!std::isinf(t) && !(t >= 1.0 && t <= budget))
      throw Error("benchmark statistics: trials to success " + std::to_string(t) + " is outside 1.." + std::to_string(budget));
}

// aRT without the checks (the bootstrap calls it once per resample).
double art(const std::vector<double>& trials_to_success, int budget) {
  double used = 0.0;
  int successes = 0;
  for (const double t : trials_to_success) {
    if (std::isinf(t)) {
      used += budget;
    } else {
      used += t;
      ++successes;
    }
  }
  return successes ? used / successes : kInfinity;
}

Interval percentile_interval(const std::vector<double>& values) {
  return {censored_quantile(values, 0.025), censored_quantile(values, 0.975)};
}

void check_bootstrap(const std::vector<double>& trials_to_success, int budget, int resamples) {
  check_trials(trials_to_success, budget);
  if (trials_to_success.empty()) throw Error("bootstrap: no runs to resample");
  if (resamples < 1) throw Error("bootstrap: " + std::to_string(resamples) + " resamples, expected at least 1");
}

}  // namespace

Interval wilson_interval(int successes, int runs, double z) {
  if (runs < 1 || successes < 0 || successes > runs)
    throw Error("Wilson interval: " + std::to_string(successes) + " successes of " + std::to_string(runs) + " runs");
  const double n = runs;
  const double p = successes / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double average_running_time(const std::vector<double>& trials_to_success, int budget) {
  check_trials(trials_to_success, budget);
  return art(trials_to_success, budget);
}

BootstrapIntervals bootstrap_intervals(const std::vector<double>& trials_to_success, int budget, int resamples,
                                       std::uint64_t seed) {
  check_bootstrap(trials_to_success, budget, resamples);
  bo::Random random(seed);
  const std::size_t n = trials_to_success.size();
  std::vector<double> sample(n), arts, medians;
  arts.reserve(static_cast<std::size_t>(resamples));
  medians.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (double& x : sample) x = trials_to_success[random.below(n)];
    arts.push_back(art(sample, budget));
    medians.push_back(censored_quantile(sample, 0.5));
  }
  return {percentile_interval(arts), percentile_interval(medians)};
}

std::vector<Interval> bootstrap_success_rate_band(const std::vector<double>& trials_to_success, int budget, int resamples,
                                                  std::uint64_t seed) {
  check_bootstrap(trials_to_success, budget, resamples);
  bo::Random random(seed);
  const std::size_t n = trials_to_success.size();
  const auto levels = static_cast<std::size_t>(budget) + 1;
  std::vector<std::vector<double>> rates(levels);  // rates[k]: one fraction per resample
  for (std::vector<double>& r : rates) r.reserve(static_cast<std::size_t>(resamples));
  std::vector<int> first_success(levels);  // resampled runs whose first success is at trial k
  for (int r = 0; r < resamples; ++r) {
    std::fill(first_success.begin(), first_success.end(), 0);
    for (std::size_t i = 0; i < n; ++i) {  // the draws of bootstrap_intervals, in its order
      const double t = trials_to_success[random.below(n)];
      if (!std::isinf(t)) ++first_success[static_cast<std::size_t>(std::ceil(t))];  // t <= k  <=>  ceil(t) <= k
    }
    int within = 0;
    for (std::size_t k = 0; k < levels; ++k) {
      within += first_success[k];
      rates[k].push_back(static_cast<double>(within) / static_cast<double>(n));
    }
  }
  std::vector<Interval> band;
  for (const std::vector<double>& r : rates) band.push_back(percentile_interval(r));
  return band;
}

Interval bootstrap_median_interval(const std::vector<double>& values, int resamples, std::uint64_t seed) {
  if (values.empty()) throw Error("bootstrap: no values to resample");
  if (resamples < 1) throw Error("bootstrap: " + std::to_string(resamples) + " resamples, expected at least 1");
  bo::Random random(seed);
  std::vector<double> sample(values.size()), medians;
  medians.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (double& x : sample) x = values[random.below(values.size())];
    medians.push_back(censored_quantile(sample, 0.5));
  }
  return percentile_interval(medians);
}

std::uint64_t bootstrap_seed(std::uint64_t sweep_seed, const std::string& optimizer) {
  return splitmix64_finalizer(io::fnv1a(optimizer) ^ (sweep_seed + kGoldenGamma));
}

}  // namespace wbtune::evaluation
