// `wbtune bench bo`: cost of one BO iteration on the paper's grids and without a grid in 20-D,
// with and without the failure classifier in 4-D, peak memory of the 160,000-point grid, and the default preset's regret on Branin and
// Hartmann-6 (10 seeds, 10 initial + 40 BO evaluations). --bo-overrides changes the default
// preset for the continuous and regret figures, so an ablation is measured in the same run
// conditions.
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/bo/benchmark_functions.hpp"
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_settings_json.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using wbtune::bo::BayesianOptimizer;
using wbtune::bo::Random;
using wbtune::bo::SearchSpace;
using wbtune::bo::Settings;
using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Peak resident set (VmHWM) in MB, from /proc/self/status.
double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

// Median time of observe(n-th sample) + suggest() with n - 1 samples already in the model.
// With `failures`, samples with x_0 < 0.4 fail: the cost's minimum (0.3, ...) lies among them, so
// with safety every suggestion needs the safe candidate search (the worst case).
double iteration_ms(const Settings& settings, int dimension, int samples, int repeats, bool failures = false) {
  const SearchSpace space(Eigen::VectorXd::Zero(dimension), Eigen::VectorXd::Ones(dimension));
  auto cost = [](const Eigen::VectorXd& x) {
    double sum = 0.1 * std::sin(10.0 * x[0]);
    for (Eigen::Index d = 0; d < x.size(); ++d) sum += (x[d] - 0.3) * (x[d] - 0.3);
    return sum;
  };
  Random random(17);
  BayesianOptimizer base(space, settings);
  for (int i = 0; i < samples - 1; ++i) {
    Eigen::VectorXd x(dimension);
    for (int d = 0; d < dimension; ++d) x[d] = random.uniform();
    const bool failed = failures && x[0] < 0.4;
    base.observe(x, failed ? 2.0 : cost(x), failed);
  }
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    BayesianOptimizer bo = base;
    Eigen::VectorXd x(dimension);
    for (int d = 0; d < dimension; ++d) x[d] = random.uniform();
    const bool failed = failures && x[0] < 0.4;
    const auto start = Clock::now();
    bo.observe(x, failed ? 2.0 : cost(x), failed);
    bo.suggest();
    times.push_back(elapsed_ms(start));
  }
  return wbtune::cli::quantile(times, 0.5);
}

struct RegretResult {
  double median_regret;
  double median_ms_per_iteration;
};

RegretResult regret_protocol(const Settings& preset, const wbtune::bo::BenchmarkFunction& f, int seeds, int initial,
                             int iterations) {
  std::vector<double> regrets, times;
  for (int s = 0; s < seeds; ++s) {
    Settings settings = preset;
    settings.seed = 100 + static_cast<std::uint64_t>(s);
    settings.initial_points = initial;
    BayesianOptimizer bo(SearchSpace(f.lower, f.upper), settings);
    for (int i = 0; i < initial + iterations; ++i) {
      const auto start = Clock::now();
      const Eigen::VectorXd x = bo.suggest();
      const double ms = elapsed_ms(start);
      if (i >= initial) times.push_back(ms);
      bo.observe(x, f.f(x));
    }
    regrets.push_back(bo.best().y - f.minimum);
  }
  return {wbtune::cli::quantile(regrets, 0.5), wbtune::cli::quantile(times, 0.5)};
}

void run(bool json, const std::string& overrides) {
  Settings preset = wbtune::bo::default_settings();
  if (!overrides.empty()) {
    try {
      preset = wbtune::record::bo_settings_from_json(nlohmann::json::parse(overrides), preset);
    } catch (const nlohmann::json::exception& e) {
      throw wbtune::Error("--bo-overrides is not JSON: " + overrides + " (" + e.what() + ")");
    }
  }
  wbtune::record::BenchFigures figures;
  Settings paper = wbtune::bo::paper_settings();
  paper.stopping.max_iterations = 0;
  // The big grid first, so the peak-RSS growth is the grid search's own.
  const double rss_before = peak_rss_mb();
  figures.set("iter_ms_grid160000_n30", iteration_ms(paper, 4, 30, 7));
  figures.set("peak_mb_grid160000", peak_rss_mb() - rss_before);
  figures.set("iter_ms_grid400_n10", iteration_ms(paper, 2, 10, 51));
  Settings continuous = preset;
  figures.set("iter_ms_cont_d20_n100", iteration_ms(continuous, 20, 100, 5));
  // The failure classifier's cost (bo/safe_search.hpp): 4-D, 30 trials, a third of them failed,
  // without and with safety, in the same run.
  Settings unsafe = preset, safe = preset;
  unsafe.safety.mode = wbtune::bo::SafetyMode::off;
  safe.safety.floating_base_only = false;
  if (safe.safety.mode == wbtune::bo::SafetyMode::off) safe.safety.mode = wbtune::bo::SafetyMode::expand;
  const double unsafe_ms = iteration_ms(unsafe, 4, 30, 21, true);
  const double safe_ms = iteration_ms(safe, 4, 30, 21, true);
  figures.set("iter_ms_cont_d4_n30_failures", unsafe_ms);
  figures.set("iter_ms_safe_d4_n30_failures", safe_ms);
  figures.set("safe_to_plain_iteration_ratio", safe_ms / unsafe_ms);
  const RegretResult branin = regret_protocol(preset, wbtune::bo::branin(), 10, 10, 40);
  figures.set("branin_median_regret", branin.median_regret);
  figures.set("branin_median_ms_per_iter", branin.median_ms_per_iteration);
  const RegretResult hartmann6 = regret_protocol(preset, wbtune::bo::hartmann6(), 10, 10, 40);
  figures.set("hartmann6_median_regret", hartmann6.median_regret);
  figures.set("hartmann6_median_ms_per_iter", hartmann6.median_ms_per_iteration);
  wbtune::cli::print_bench_result(figures, json);
}

const wbtune::cli::RegisterCommand reg{
    {"bench", "bo", "BO iteration cost (paper grids, continuous 20-D), grid memory, regret on Branin/Hartmann-6",
     [](CLI::App& app) {
       static bool json = false;
       static std::string overrides;
       app.add_flag("--json", json, "print the figures as one JSON object on the last line");
       app.add_option("--bo-overrides", overrides,
                      "JSON object applied to the default preset for the continuous and regret figures (ablations)");
       app.callback([] { run(json, overrides); });
     }}};

}  // namespace
