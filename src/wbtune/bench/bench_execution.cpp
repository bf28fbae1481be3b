// `wbtune bench execution`: what running trials outside wbtune costs and whether it changes
// anything. Each scenario is optimised in process and through the command route with this
// executable's own `play-trial` as the trial program (a process per trial that loads the
// scenario, runs wbtune's rollout of the reference and writes its log), the same budget and
// seed; the optimiser's work is the same in both, so the difference of the wall times is the
// route's cost: writing the reference, starting the program (which loads the scenario and the
// model), writing and reading the log, scoring it.
// Figures per scenario (key suffix: fixed / floating for the two shipped ones): trials,
// in_process_trial_s (the rollout, median), command_trial_s ((command run wall time) / trials),
// command_overhead_per_trial_s, command_overhead_ratio (overhead / rollout), max_omega_diff and
// max_cost_diff between the two runs' trials (0 when the route reproduces the run exactly).
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/execution/command_executor.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Run {
  double wall_s = 0.0;
  std::vector<wbtune::record::TrialRecord> trials;
};

Run optimise(const wbtune::scenario::TrialRunner& runner, const fs::path& dir, int max_trials,
             const wbtune::execution::TrialExecutor* executor) {
  wbtune::optim::TaskOptimizationOptions options;
  options.out_dir = dir.string();
  options.overwrite = true;
  options.max_trials = max_trials;
  options.executor = executor;
  const auto start = Clock::now();
  wbtune::optim::optimize_task(runner, options);
  Run run;
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  run.trials = wbtune::record::read_trial_log(dir / "trials.jsonl").records;
  return run;
}

std::string this_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw wbtune::Error("bench execution: cannot find this executable (/proc/self/exe): " + ec.message());
  return self.string();
}

void run(const std::vector<std::string>& scenarios, int max_trials, bool json) {
  const wbtune::execution::CommandExecutor play({"'" + this_executable() + "' play-trial {reference} > /dev/null", 600, 1});
  const wbtune::io::ScratchFolder scratch("wbtune-bench-execution-");
  std::vector<std::string> names;
  std::vector<bool> floating;
  std::vector<std::unique_ptr<wbtune::scenario::TrialRunner>> runners;
  for (const std::string& file : scenarios) {
    runners.push_back(std::make_unique<wbtune::scenario::TrialRunner>(wbtune::scenario::load_scenario(file)));
    names.push_back(fs::path(file).stem().string());
    floating.push_back(runners.back()->robot().floating_base());
  }
  const std::vector<std::string> suffixes = wbtune::cli::bench_suffixes(names, floating);
  wbtune::record::BenchFigures figures;
  for (std::size_t s = 0; s < runners.size(); ++s) {
    const Run in_process = optimise(*runners[s], scratch.path() / (names[s] + "-in-process"), max_trials, nullptr);
    const Run command = optimise(*runners[s], scratch.path() / (names[s] + "-command"), max_trials, &play);
    double omega_diff = 0.0, cost_diff = 0.0;
    std::vector<double> rollout;
    const std::size_t n = std::min(in_process.trials.size(), command.trials.size());
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = in_process.trials[i];
      const auto& b = command.trials[i];
      for (std::size_t k = 0; k < a.omega.size(); ++k) omega_diff = std::max(omega_diff, std::abs(a.omega[k] - b.omega[k]));
      cost_diff = std::max(cost_diff, std::abs(a.cost.objective - b.cost.objective));
      rollout.push_back(a.rollout_wall_s);
    }
    if (in_process.trials.size() != command.trials.size()) omega_diff = cost_diff = std::numeric_limits<double>::infinity();
    const double trials = static_cast<double>(command.trials.size());
    const double rollout_s = wbtune::cli::quantile(rollout, 0.5);
    const double overhead = (command.wall_s - in_process.wall_s) / trials;
    std::cout << std::fixed << std::setprecision(3) << names[s] << ": " << command.trials.size() << " trials; in process "
              << in_process.wall_s << " s (rollout " << rollout_s << " s a trial), through the command route " << command.wall_s
              << " s: " << overhead << " s a trial more (" << 100.0 * overhead / rollout_s << " % of a rollout); largest differences "
              << std::scientific << omega_diff << " in omega, " << cost_diff << " in cost" << std::endl;
    const std::string& k = suffixes[s];
    figures.set("trials_" + k, static_cast<int>(trials));
    figures.set("in_process_trial_s_" + k, rollout_s);
    figures.set("command_trial_s_" + k, command.wall_s / trials);
    figures.set("command_overhead_per_trial_s_" + k, overhead);
    figures.set("command_overhead_ratio_" + k, overhead / rollout_s);
    figures.set("max_omega_diff_" + k, omega_diff);
    figures.set("max_cost_diff_" + k, cost_diff);
  }
  wbtune::cli::print_bench_result(figures, json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "execution",
     "the command route (a trial program per trial) against in-process trials: overhead per trial and differences",
     [](CLI::App& app) {
       static bool json = false;
       static int max_trials = 5;
       static std::vector<std::string> scenarios;
       app.add_flag("--json", json, "print the figures as one JSON object on the last line");
       app.add_option("--max-trials", max_trials, "optimisation trials after the nominal one (default 5)")
           ->check(wbtune::cli::whole_number(1, 1000));
       app.add_option("--scenario", scenarios, "scenario files (default: the obstacle and heavy-weight scenarios)");
       app.callback([] { run(scenarios.empty() ? wbtune::cli::shipped_bench_scenarios() : scenarios, max_trials, json); });
     }}};

}  // namespace
