#include "wbtune/evaluation/benchmark_run.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/evaluation/box_reflection.hpp"
#include "wbtune/experience/warm_start_optimizer.hpp"
#include "wbtune/optim/trial_score.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace wbtune::evaluation {

namespace {

using Clock = std::chrono::steady_clock;

// The benchmark keeps a trial as its trials.jsonl record, without the per-trial log fields
// (omega_names: the instance's scenario names them).
record::TrialRecord scored(int index, scenario::TrialOutcome& outcome, cost::CostNormaliser& normaliser, double failure_cost) {
  const optim::TrialScore score = optim::score_trial(outcome, normaliser, failure_cost);
  return optim::make_trial_record(index, outcome, score, {});
}

// What a benchmark run asks of the optimiser: a name of benchmark_optimizers() (a kind alone
// is its default preset, whatever the scenario's `preset` says), the scenario's settings
// blocks, and the whole budget spent (no optimiser stops itself).
// nominal_seen: the nominal omega as the optimiser sees it (reflected with --reflect).
optimizers::OptimizerRequest benchmark_request(const scenario::TrialRunner& runner, const std::string& optimizer, std::uint64_t seed,
                                               const Eigen::VectorXd& nominal_seen) {
  const scenario::Scenario& s = runner.scenario();
  optimizers::OptimizerRequest request =
      runner.optimizer_request(optimizers::identify_optimizer({optimizer, std::nullopt, s.optimisation.optimizer.settings}), seed);
  request.may_stop = false;
  request.default_point = nominal_seen;
  return request;
}

BenchmarkRun empty_run(int instance, const std::string& optimizer, std::uint64_t seed, int budget) {
  BenchmarkRun run;
  run.instance = instance;
  run.optimizer = optimizer;
  run.seed = seed;
  run.budget = budget;
  return run;
}

void check_run_arguments(const std::string& optimizer, int budget, int batch) {
  check_benchmark_optimizer(optimizer);
  if (budget < 1) throw Error("--budget must be >= 1, got " + std::to_string(budget));
  if (batch < 1 || batch > budget)
    throw Error("--batch must be in [1, --budget " + std::to_string(budget) + "], got " + std::to_string(batch));
}

// After the nominal batch: batches of suggestions, each run then observed, until the first
// success (unless full_budget), the budget, or the optimiser's own stop. Returns why it ended.
template <class RunTrial, class Observe>
std::string optimise_after_nominal(optimizers::Optimizer& opt, const BenchmarkRun& run, int budget, int batch, bool full_budget,
                                   const RunTrial& run_trial, const Observe& observe) {
  bool stop_now = run.trials_to_success && !full_budget;
  while (!stop_now && static_cast<int>(run.trials.size()) <= budget) {
    const int next = static_cast<int>(run.trials.size());
    const std::vector<optimizers::Suggestion> proposed = batch > 1 ? opt.suggest_batch(std::min(batch, budget - next + 1))
                                                              : std::vector<optimizers::Suggestion>{{opt.suggest(), std::nullopt}};
    for (const optimizers::Suggestion& p : proposed) run_trial(static_cast<int>(run.trials.size()), p.omega);
    for (std::size_t k = static_cast<std::size_t>(next); k < run.trials.size(); ++k) observe(k);
    stop_now = run.trials_to_success && !full_budget;
    if (const std::string reason = opt.stop_reason(); !stop_now && !reason.empty()) return "the optimiser stopped: " + reason;
  }
  return stop_now ? "first success" : "budget of " + std::to_string(budget) + " trials spent";
}

}  // namespace

const std::vector<std::string>& benchmark_optimizers() {
  static const std::vector<std::string> names = optimizers::distinct_optimizer_names();
  return names;
}

void check_benchmark_optimizer(const std::string& name) {
  const std::vector<std::string>& names = benchmark_optimizers();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  const std::string expected = joined(names);
  throw Error("--optimizers: '" + name + "' is not a benchmark optimiser; expected one of " + expected);
}

void check_optimizer_fits(const scenario::TrialRunner& runner, const std::string& optimizer) {
  check_benchmark_optimizer(optimizer);
  try {
    (void)optimizers::make_optimizer(benchmark_request(runner, optimizer, 1, runner.default_omega()));
  } catch (const Error& e) {
    throw Error("--optimizers: '" + optimizer + "' cannot run on " + runner.scenario().file + ": " + e.what());
  }
}

BenchmarkRun run_benchmark(const ProblemInstance& instance, const std::string& optimizer, int budget, std::uint64_t seed,
                           bool full_budget, int batch, bool reflect, const OptimizerWrap& wrap) {
  check_run_arguments(optimizer, budget, batch);
  const auto start = Clock::now();
  const scenario::TrialRunner runner(instance.scenario);
  const scenario::Scenario& s = runner.scenario();
  const Eigen::VectorXd& lower = runner.bounds().lower;
  const Eigen::VectorXd& upper = runner.bounds().upper;
  const std::vector<int> axes = reflect ? draw_reflected_axes(seed, static_cast<int>(lower.size())) : std::vector<int>{};
  // The optimiser's coordinates and the trial's: the same point seen in the reflected box.
  const auto flipped = [&](const Eigen::VectorXd& x) { return evaluation::reflect(x, axes, lower, upper); };
  const Eigen::VectorXd nominal_seen = flipped(runner.default_omega());
  std::unique_ptr<optimizers::Optimizer> opt = optimizers::make_optimizer(benchmark_request(runner, optimizer, seed, nominal_seen));
  if (wrap) opt = wrap(std::move(opt), runner, axes);

  BenchmarkRun run = empty_run(instance.index, optimizer, seed, budget);
  if (reflect) run.reflected_axes = axes;
  cost::CostNormaliser normaliser(s.cost);
  const double failure_cost = s.termination.failure_cost;
  std::vector<Eigen::VectorXd> seen;  // per trial, where the optimiser observes it
  // Trial `index` at omega, seen by the optimiser at x, kept; true when it was the run's first success.
  const auto run_at = [&](int index, const Eigen::VectorXd& x, const Eigen::VectorXd& omega) {
    seen.push_back(x);
    scenario::TrialOutcome outcome = runner.run(omega);
    run.rollout_wall_s += outcome.wall_time;
    run.trials.push_back(scored(index, outcome, normaliser, failure_cost));
    if (!outcome.success || run.trials_to_success) return false;
    run.trials_to_success = index;
    return true;
  };
  const auto run_trial = [&](int index, const Eigen::VectorXd& x) {
    const bool first_success = run_at(index, x, flipped(x));
    if (batch == 1) {  // the optimiser's prediction is of its one suggestion
      run.trials.back().predicted_failure_probability = opt->predicted_failure_probability();
      if (opt->predicted_failure_probability()) run.trials.back().safety_bound_met = opt->met_safety_bound();
    }
    return first_success;
  };
  const auto observe = [&](std::size_t k) {
    const record::TrialRecord& t = run.trials[k];
    opt->observe_trial(seen[k], t.cost.objective, t.failure.has_value());
    opt->observe_facts(seen[k], experience::trial_facts(t));
  };
  // Batch 0: the nominal trial, with what the optimiser proposes beside it (as optimize --parallel).
  std::vector<optimizers::Suggestion> beside = batch > 1 ? opt->suggest_alongside(nominal_seen, std::min(batch - 1, budget))
                                                    : std::vector<optimizers::Suggestion>{};
  run_at(0, nominal_seen, runner.default_omega());  // the nominal omega itself, not reflected twice
  for (const optimizers::Suggestion& p : beside) run_trial(static_cast<int>(run.trials.size()), p.omega);
  if (run.trials.front().success) {
    run.end_reason = "the nominal trial succeeded";
  } else {
    for (std::size_t k = 0; k < run.trials.size(); ++k) observe(k);
    run.end_reason = optimise_after_nominal(*opt, run, budget, batch, full_budget, run_trial, observe);
  }
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

std::vector<double> best_objective_after(const BenchmarkRun& run) {
  std::vector<double> best(static_cast<std::size_t>(run.budget) + 1, std::numeric_limits<double>::quiet_NaN());
  double so_far = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < best.size(); ++k) {
    if (k < run.trials.size()) so_far = std::min(so_far, run.trials[k].cost.objective);
    if (!run.trials.empty()) best[k] = so_far;
  }
  return best;
}

}  // namespace wbtune::evaluation
