// `wbtune bench parallel`: what `optimize --parallel N` buys on this machine. The same
// scenario is optimised one trial at a time and N at a time, alternately, --repeats times, in
// scratch folders; for each it measures the wall time from the start of the run until its
// first successful trial was logged (the user's wait), the trials until then, the whole run,
// and the parallel machinery's cost per trial (process start, transfer, reading the result:
// summary.json's "parallel" block, trial_batch.hpp).
// Figures (medians over the repeats): sequential_first_success_s, parallel_first_success_s,
// first_success_ratio (parallel / sequential, both from the same repeats), sequential_wall_s,
// parallel_wall_s, sequential_trials_to_success, parallel_trials_to_success,
// worker_overhead_fraction (overhead / rollout time of the trials that ran in workers),
// worker_overhead_per_trial_s, parallel (N), repeats.
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RunFigures {
  double first_success_s = std::numeric_limits<double>::quiet_NaN();
  double wall_s = 0.0;
  std::optional<int> trials_to_success;
  double overhead_fraction = 0.0;
  double overhead_per_trial_s = 0.0;
};

RunFigures optimise_once(const wbtune::scenario::TrialRunner& runner, int parallel, const std::string& preset,
                         const fs::path& dir) {
  wbtune::optim::TaskOptimizationOptions options;
  options.out_dir = dir.string();
  options.overwrite = true;
  options.parallel = parallel;
  if (!preset.empty()) options.preset = preset;
  RunFigures figures;
  const auto start = Clock::now();
  options.on_trial = [&](const wbtune::record::TrialRecord& trial) {
    if (trial.success && !(figures.first_success_s >= 0.0))
      figures.first_success_s = std::chrono::duration<double>(Clock::now() - start).count();
  };
  const wbtune::record::RunSummary summary = wbtune::optim::optimize_task(runner, options);
  figures.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  figures.trials_to_success = summary.trials_to_success;
  if (summary.optimisation && summary.optimisation->parallel) {
    const wbtune::record::ParallelRun& p = *summary.optimisation->parallel;
    figures.overhead_fraction = p.worker_overhead_fraction;
    figures.overhead_per_trial_s = p.trials_in_workers > 0 ? p.worker_overhead_s / p.trials_in_workers : 0.0;
  }
  return figures;
}

nlohmann::json median_or_null(const std::vector<double>& samples) {
  for (double x : samples)
    if (!(x >= 0.0)) return nullptr;  // a run without a success: no time to compare
  return wbtune::cli::quantile(samples, 0.5);
}

void run(const std::string& scenario_file, int parallel, int repeats, const std::string& preset, bool json) {
  if (parallel < 2) throw wbtune::Error("bench parallel: --parallel must be >= 2, got " + std::to_string(parallel));
  const wbtune::scenario::TrialRunner runner(wbtune::scenario::load_scenario(scenario_file));
  const wbtune::io::ScratchFolder scratch("wbtune-bench-parallel-");
  std::vector<double> seq_first, par_first, seq_wall, par_wall, fraction, per_trial, ratio;
  std::vector<double> seq_trials, par_trials;
  for (int r = 0; r < repeats; ++r) {
    const RunFigures seq = optimise_once(runner, 1, preset, scratch.path() / "sequential");
    const RunFigures par = optimise_once(runner, parallel, preset, scratch.path() / "parallel");
    std::cout << std::fixed << std::setprecision(3) << "repeat " << r + 1 << ": sequential first success after "
              << seq.first_success_s << " s (trial " << (seq.trials_to_success ? std::to_string(*seq.trials_to_success) : "-")
              << "), whole run " << seq.wall_s << " s; --parallel " << parallel << ": " << par.first_success_s << " s (trial "
              << (par.trials_to_success ? std::to_string(*par.trials_to_success) : "-") << "), whole run " << par.wall_s
              << " s, worker overhead " << 100.0 * par.overhead_fraction << " % of the rollouts" << std::endl;
    seq_first.push_back(seq.first_success_s);
    par_first.push_back(par.first_success_s);
    ratio.push_back(par.first_success_s / seq.first_success_s);
    seq_wall.push_back(seq.wall_s);
    par_wall.push_back(par.wall_s);
    fraction.push_back(par.overhead_fraction);
    per_trial.push_back(par.overhead_per_trial_s);
    seq_trials.push_back(seq.trials_to_success ? *seq.trials_to_success : -1.0);
    par_trials.push_back(par.trials_to_success ? *par.trials_to_success : -1.0);
  }
  const nlohmann::json figures = {{"scenario", scenario_file},
                                  {"parallel", parallel},
                                  {"repeats", repeats},
                                  {"sequential_first_success_s", median_or_null(seq_first)},
                                  {"parallel_first_success_s", median_or_null(par_first)},
                                  {"first_success_ratio", median_or_null(ratio)},
                                  {"sequential_wall_s", wbtune::cli::quantile(seq_wall, 0.5)},
                                  {"parallel_wall_s", wbtune::cli::quantile(par_wall, 0.5)},
                                  {"sequential_trials_to_success", median_or_null(seq_trials)},
                                  {"parallel_trials_to_success", median_or_null(par_trials)},
                                  {"worker_overhead_fraction", wbtune::cli::quantile(fraction, 0.5)},
                                  {"worker_overhead_per_trial_s", wbtune::cli::quantile(per_trial, 0.5)}};
  wbtune::cli::print_bench_result(figures, json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "parallel",
     "wall time to the first success of optimize, one trial at a time vs --parallel N, and the workers' overhead",
     [](CLI::App& app) {
       static bool json = false;
       static int parallel = 2;
       static int repeats = 3;
       static std::string preset;
       static std::string scenario = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/heavy_weight.yaml";
       app.add_flag("--json", json, "print the figures as one JSON object on the last line");
       app.add_option("--parallel", parallel, "trials at a time in the parallel runs (default 2)")
           ->check(wbtune::cli::whole_number(2, 1024));
       app.add_option("--repeats", repeats, "sequential and parallel runs, alternately (default 3)")
           ->check(wbtune::cli::whole_number(1, 1000));
       app.add_option("--preset", preset, "BO preset (default: the scenario's)")->check(CLI::IsMember(wbtune::optimizers::preset_names()));
       app.add_option("--scenario", scenario, "scenario file (default: scenarios/heavy_weight.yaml)");
       app.callback([] { run(scenario, parallel, repeats, preset, json); });
     }}};

}  // namespace
