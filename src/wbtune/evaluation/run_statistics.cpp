#include "wbtune/evaluation/run_statistics.hpp"

#include "wbtune/common/error.hpp"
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

OptimizerStatistics summarise_runs(const std::string& optimizer, const std::vector<BenchmarkRun>& runs, int budget) {
  OptimizerStatistics s;
  s.optimizer = optimizer;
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
  return s;
}

}  // namespace wbtune::evaluation
