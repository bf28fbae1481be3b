#include "wbtune/evaluation/optimizer_comparison.hpp"

#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/benchmark_statistics.hpp"
#include "wbtune/evaluation/run_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

namespace wbtune::evaluation {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double trials_of(const BenchmarkRun& run) { return run.trials_to_success ? *run.trials_to_success : kInfinity; }

// The ratio of two aRTs: 0 when only A succeeded, +inf when only B did, NaN when neither did.
double art_ratio(double art_a, double art_b) {
  if (std::isinf(art_a) && std::isinf(art_b)) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(art_b)) return 0.0;
  return art_a / art_b;  // +inf when only art_a is
}

std::optional<double> finite_or_none(double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; }

// 2.5 % and 97.5 % quantiles of the defined resampled ratios (+inf stays a bound of nullopt).
record::ConfidenceInterval ratio_interval(std::vector<double> ratios) {
  if (ratios.empty()) return {};
  return {finite_or_none(censored_quantile(ratios, 0.025)), finite_or_none(censored_quantile(ratios, 0.975))};
}

void sign_counts(const PairedRuns& runs, record::OptimizerComparison& c) {
  for (std::size_t i = 0; i < runs.a.size(); ++i) {
    if (runs.a[i] < runs.b[i]) ++c.a_fewer;
    else if (runs.b[i] < runs.a[i]) ++c.b_fewer;
    else ++c.ties;
  }
  c.sign_test_p = sign_test_p(c.a_fewer, c.b_fewer);
}

void bootstrap_ratio(const PairedRuns& runs, int budget, int resamples, std::uint64_t seed,
                     record::OptimizerComparison& c) {
  bo::Random random(seed);
  const std::size_t n = runs.a.size();
  std::vector<double> a(n), b(n), ratios;
  ratios.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = random.below(n);
      a[i] = runs.a[k];
      b[i] = runs.b[k];
    }
    const double ratio = art_ratio(average_running_time(a, budget), average_running_time(b, budget));
    if (std::isnan(ratio)) ++c.undefined_resamples;
    else ratios.push_back(ratio);
  }
  c.art_ratio_interval = ratio_interval(std::move(ratios));
}

std::string number_text(const std::optional<double>& x) {
  if (!x) return "∞";
  std::ostringstream s;
  s << std::setprecision(3) << *x;
  return s.str();
}

}  // namespace

PairedRuns paired_runs(const std::vector<BenchmarkRun>& a, const std::vector<BenchmarkRun>& b) {
  std::map<std::pair<int, int>, double> of_b;
  for (const BenchmarkRun& run : b)
    if (run.error.empty()) of_b[{run.instance, run.repeat.value_or(0)}] = trials_of(run);
  std::map<std::pair<int, int>, double> of_a;
  for (const BenchmarkRun& run : a)
    if (run.error.empty()) of_a[{run.instance, run.repeat.value_or(0)}] = trials_of(run);
  PairedRuns pairs;
  for (const auto& [key, trials] : of_a) {
    const auto found = of_b.find(key);
    if (found == of_b.end()) continue;
    pairs.a.push_back(trials);
    pairs.b.push_back(found->second);
  }
  return pairs;
}

double sign_test_p(int wins, int losses) {
  if (wins < 0 || losses < 0) throw Error("sign test: negative counts " + std::to_string(wins) + ", " + std::to_string(losses));
  const int n = wins + losses;
  if (n == 0) return 1.0;
  const int k = std::min(wins, losses);
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space so that large n does not overflow.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

record::OptimizerComparison compare_optimizers(const std::string& a, const std::string& b, const PairedRuns& runs,
                                               int budget, int resamples, std::uint64_t seed) {
  if (runs.a.size() != runs.b.size())
    throw Error("optimiser comparison: " + std::to_string(runs.a.size()) + " runs of " + a + " against " +
                std::to_string(runs.b.size()) + " of " + b);
  if (runs.a.empty()) throw Error("optimiser comparison of " + a + " and " + b + ": no paired runs");
  if (resamples < 1) throw Error("optimiser comparison: " + std::to_string(resamples) + " resamples, expected at least 1");
  record::OptimizerComparison c;
  c.a = a;
  c.b = b;
  c.pairs = static_cast<int>(runs.a.size());
  const double ratio = art_ratio(average_running_time(runs.a, budget), average_running_time(runs.b, budget));
  c.art_ratio_kind = std::isnan(ratio) ? "undefined" : std::isinf(ratio) ? "infinite" : "finite";
  c.art_ratio = finite_or_none(ratio);
  c.bootstrap_resamples = resamples;
  c.bootstrap_seed = seed;
  bootstrap_ratio(runs, budget, resamples, seed, c);
  sign_counts(runs, c);
  return c;
}

std::string comparison_sentence(const record::OptimizerComparison& c) {
  std::ostringstream s;
  if (c.art_ratio_kind == "undefined")
    s << "neither " << c.a << " nor " << c.b << " succeeded";
  else if (c.art_ratio_kind == "infinite")
    s << c.b << " succeeded where " << c.a << " never did";
  else if (*c.art_ratio == 0.0)
    s << c.a << " succeeded where " << c.b << " never did";
  else
    s << c.a << " needs " << number_text(c.art_ratio) << "× the trials of " << c.b << " ["
      << number_text(c.art_ratio_interval.low) << ", " << number_text(c.art_ratio_interval.high) << "]";
  s << " (aRT ratio, paired bootstrap over " << c.pairs << " runs";
  if (c.undefined_resamples > 0)
    s << ", " << c.undefined_resamples << " of " << c.bootstrap_resamples << " resamples without any success left out";
  s << "; fewer trials to success: " << c.a << " in " << c.a_fewer << ", " << c.b << " in " << c.b_fewer << ", " << c.ties
    << (c.ties == 1 ? " tie" : " ties") << "; sign test p = " << std::setprecision(3) << c.sign_test_p << ")";
  return s.str();
}

}  // namespace wbtune::evaluation
