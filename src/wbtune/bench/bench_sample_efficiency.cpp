// `wbtune bench sample-efficiency`: every optimiser on every valid instance of a problem
// family, in parallel worker processes; success rate and trials to first success per
// optimiser (evaluation/sample_efficiency.hpp describes the protocol and the files).
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/sample_efficiency.hpp"
#include "wbtune/record/benchmark_summary.hpp"

#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

namespace {

struct Args {
  std::string family = "obstacle";
  std::string scenario;
  int instances = 10;
  int budget = 30;
  int repeats = 1;
  bool reflect = false;
  std::vector<std::string> optimizers = wbtune::evaluation::benchmark_optimizers();  // every one
  int jobs = 1;
  long long seed = 1;
  std::string out;
  bool full_budget = false;
  int batch = 1;
  int check_levels = 0;
  bool held_out = false;
  double failure_cost = 0.0;  // 0: the scenario's
  std::string reuse_checks;
  std::string bo_overrides;
  std::string learn_into, experience;
  bool json = false;
};

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ",") + n;
  return text;
}

void run(const Args& args) {
  wbtune::evaluation::SampleEfficiencyOptions options;
  options.family = wbtune::evaluation::family_from_name(args.family);
  options.scenario_file = args.scenario;
  options.instances = args.instances;
  options.budget = args.budget;
  options.repeats = args.repeats;
  options.reflect = args.reflect;
  options.optimizers = args.optimizers;
  options.jobs = args.jobs;
  options.seed = static_cast<std::uint64_t>(args.seed);
  options.out_dir = args.out;
  options.full_budget = args.full_budget;
  options.batch = args.batch;
  options.check_levels = args.check_levels;
  options.held_out = args.held_out;
  if (args.failure_cost > 0.0) options.failure_cost = args.failure_cost;
  options.reuse_checks = args.reuse_checks;
  options.bo_overrides = args.bo_overrides;  // JSON text, checked by run_sample_efficiency
  options.learn_into = args.learn_into;
  options.warm_from = args.experience;
  options.progress = &std::cout;
  const wbtune::record::BenchmarkSummary summary = wbtune::evaluation::run_sample_efficiency(options);
  std::ifstream table(std::filesystem::path(args.out) / "summary.md");
  std::cout << table.rdbuf() << "\n";
  std::cout << "sample-efficiency: " << summary.instances_valid << " of " << summary.instances_generated
            << " instances valid, " << summary.wall_s << " s; results in " << args.out << std::endl;
  if (!summary.figure_error.empty()) std::cerr << "sample-efficiency: no figure: " << summary.figure_error << "\n";
  if (args.json) wbtune::cli::print_bench_json_line(wbtune::record::to_json(summary).dump());
}

const wbtune::cli::RegisterCommand reg{
    {"bench", "sample-efficiency",
     "Trials to first success of every optimiser on a family of problem instances (BO vs CMA-ES, NLopt, random)",
     [](CLI::App& app) {
       static Args args;
       app.add_option("--family", args.family, "Problem family")
           ->check(CLI::IsMember(wbtune::evaluation::family_names()))
           ->capture_default_str();
       app.add_option("--scenario", args.scenario, "Base scenario YAML (default: the family's shipped scenario)");
       app.add_option("--instances", args.instances, "Instances generated (each checked; invalid ones are dropped)")
           ->check(wbtune::cli::whole_number(1, std::numeric_limits<int>::max()))
           ->capture_default_str();
       app.add_option("--budget", args.budget, "Optimisation trials per run after the nominal trial")
           ->check(wbtune::cli::whole_number(1, std::numeric_limits<int>::max()))
           ->capture_default_str();
       app.add_option("--repeats", args.repeats,
                      "Runs per instance and optimiser, each with its own seed (repeat 0: seed + instance, as with one)")
           ->check(wbtune::cli::whole_number(1, wbtune::evaluation::kMaxRepeats))
           ->capture_default_str();
       app.add_flag("--reflect", args.reflect,
                    "Each run flips every variable's axis with probability 1/2 (drawn from its seed, the same for every "
                    "optimiser) in the box the optimisers see; the trials run, and runs.jsonl keeps, the original omega");
       app.add_option("--optimizers", args.optimizers, "Comma-separated, from: " + joined(wbtune::evaluation::benchmark_optimizers()) +
                                                           " (bo = BO with the default preset)")
           ->delimiter(',')
           ->check(CLI::IsMember(wbtune::evaluation::benchmark_optimizers()))
           ->capture_default_str();
       app.add_option("--jobs", args.jobs, "Worker processes running checks and runs in parallel")
           ->check(wbtune::cli::whole_number(1, std::numeric_limits<int>::max()))
           ->capture_default_str();
       app.add_option("--seed", args.seed, "Seed of the instances and of the optimisers")
           ->check(wbtune::cli::whole_number(0, std::numeric_limits<long long>::max()))
           ->capture_default_str();
       app.add_option("--out", args.out, "Output directory (instances.jsonl, runs.jsonl, summary.json/csv/md, success_rate.png, runtime_ecdf.png, failed_trials.png)")
           ->required();
       app.add_option("--check-levels", args.check_levels,
                      "Grid levels per variable of the instance check (default: 5 for the obstacle families, 3 for the 4-variable ones; "
                      "course checks witnesses instead)")
           ->check(CLI::Range(2, 50));
       app.add_option("--failure-cost", args.failure_cost,
                      "Cost given to a fallen or failed trial (default: the scenario's termination.failure_cost)")
           ->check(wbtune::cli::positive_number());
       app.add_option("--reuse-checks", args.reuse_checks,
                      "An earlier run's instances.jsonl: instance checks found there (same scenario, parameters and "
                      "levels) are not simulated again");
       app.add_option("--bo-overrides", args.bo_overrides,
                      "JSON object merged into the scenario's bo settings for every BO run (for ablations), e.g. "
                      "'{\"failures\": \"none\"}'");
       app.add_flag("--held-out", args.held_out,
                    "Draw the instances from the held-out range (seed + 2^63), kept apart from the tuning range");
       app.add_flag("--full-budget", args.full_budget, "Keep running after the first success (for the best-cost curves)");
       app.add_option("--batch", args.batch,
                      "Points each optimiser proposes at a time, as optimize --parallel N would (trials still count one by one)")
           ->check(wbtune::cli::whole_number(1, 100000));
       app.add_option("--learn-into", args.learn_into,
                      "Experience store (SQLite, created when absent) every run appends its trials to: run the tuning range "
                      "with it, then the held-out range with --experience (docs/experience.md)");
       app.add_option("--experience", args.experience,
                      "Experience store: every optimiser also runs warm-started from it, as NAME+experience, on the same runs");
       app.add_flag("--json", args.json, "print the summary as one JSON object on the last line");
       app.callback([] { run(args); });
     }}};

}  // namespace
