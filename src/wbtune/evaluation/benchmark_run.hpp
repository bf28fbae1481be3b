#pragma once
// One benchmark run: one optimiser on one problem instance, counted like `wbtune optimize`
// (optim/task_optimization.hpp): trial 0 is the nominal trial (default omega; it sets the
// cost normalisation and is observed by the optimiser), trials 1..budget are the optimiser's
// suggestions, and "trials to success" is the index of the first successful trial, so it lies
// in 1..budget. A run ends at its first success (unless full_budget), after `budget`
// optimisation trials, or when the optimiser itself cannot go on (CMA-ES converged, NLopt out
// of restarts). BO's own stopping rules (99 % confidence, iteration cap) are switched off, so
// BO is never stopped before the budget without a success.
#include "wbtune/evaluation/problem_family.hpp"
#include "wbtune/record/benchmark_run_record.hpp"

#include "wbtune/optimizers/optimizer.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::scenario {
class TrialRunner;
}

namespace wbtune::evaluation {

// Benchmark optimiser names: one per optimiser the registry can build
// (optimizers::distinct_optimizer_names: "bo" is BO with the default preset, "bo-paper" the
// paper's, then cmaes, random and NLopt's methods).
const std::vector<std::string>& benchmark_optimizers();
// Throws wbtune::Error naming the value when it is not one of benchmark_optimizers().
void check_benchmark_optimizer(const std::string& name);
// Throws wbtune::Error, naming the optimiser and the scenario, when the optimiser cannot run on
// the scenario's bounds (the paper preset's grid beyond about 8 variables).
void check_optimizer_fits(const scenario::TrialRunner& runner, const std::string& optimizer);

// One run's record; its JSON form, the runs.jsonl line, is record/benchmark_run_record.hpp's.
using record::BenchmarkRun;

// Runs the simulations; throws wbtune::Error for a bad optimiser name, budget or batch.
// batch > 1: the optimiser proposes its trials as `optimize --parallel batch` would (the
// nominal trial with Optimizer::suggest_alongside, then suggest_batch), each batch observed
// once all of it ran; the trials run one after the other here (the sweep runs runs in
// parallel), and a run that succeeds finishes its batch, as a parallel run would.
// reflect: the axes draw_reflected_axes(seed, variables) gives (box_reflection.hpp) are flipped
// for the optimiser: it is told the reflected nominal point, its suggestion x runs as the
// trial omega = reflect(x) and it observes the outcome at x; the trials keep the omega that
// ran and run.reflected_axes says which axes were flipped. A draw that flips nothing gives the
// unreflected run.
// wrap: when set, the optimiser the run uses is wrap(the one built, the instance's runner, the
// reflected axes): a warm start from experience (experience/warm_start_optimizer.hpp).
using OptimizerWrap = std::function<std::unique_ptr<optimizers::Optimizer>(
    std::unique_ptr<optimizers::Optimizer>, const scenario::TrialRunner&, const std::vector<int>& reflected_axes)>;
BenchmarkRun run_benchmark(const ProblemInstance& instance, const std::string& optimizer, int budget, std::uint64_t seed,
                           bool full_budget = false, int batch = 1, bool reflect = false, const OptimizerWrap& wrap = {});

// Lowest objective among trials 0..k for k = 0..budget; a run that ended earlier keeps its
// last value (the best it had found when it stopped).
std::vector<double> best_objective_after(const BenchmarkRun& run);

}  // namespace wbtune::evaluation
