// `wbtune optimize SCENARIO --out DIR`: the paper's Algorithm 1 on a scenario, then the report.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/context_flags.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/execution/command_executor.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/optim/trial_batch.hpp"
#include "wbtune/parallel/mpi_pool.hpp"
#include "wbtune/report/movie.hpp"
#include "wbtune/report/write_report.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <signal.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

namespace {

struct OptimizeArgs {
  std::string scenario, out, preset, optimizer;
  int max_trials = 0;
  int parallel = 1;
  long long seed = -1;
  bool no_report = false;
  bool no_movie = false;
  bool resume = false;
  bool overwrite = false;
  std::string trial_command;
  double trial_timeout = 600.0;
  int trial_attempts = 3;
  std::string experience;
  bool experience_read_only = false;
  int warm_trials = wbtune::experience::WarmStartSettings{}.max_warm_trials;
  std::vector<std::string> context;
};

// The first SIGINT, SIGTERM or SIGHUP: the trial under way ends at its next control period and
// is dropped, the summary is written, the run stops (exit status kExitInterrupted). A second
// one of any of them kills at once.
extern "C" void on_interrupt(int) {
  wbtune::optim::request_stop();
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);
}

void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &action, nullptr);
}

std::string outcome_text(const wbtune::record::TrialOutcome& t) {
  std::ostringstream out;
  out << (t.success ? "succeeded" : "failed") << " (trial " << t.trial << ", goal error ";
  if (t.goal_error_m) out << *t.goal_error_m << " m)";
  else out << "unknown)";
  return out.str();
}

// One line: why the run stopped, the nominal trial, the best observed, the recommendation.
void print_outcome(const wbtune::record::RunSummary& summary) {
  const wbtune::record::OptimizationEnd& end = summary.optimisation.value();
  std::cout << "optimize: " << (summary.already_finished ? "the run had finished: " : "") << end.stop_reason << "; nominal "
            << (summary.nominal.success ? "succeeded" : "failed") << ", best observed " << outcome_text(summary.optimized);
  if (end.recommended && end.recommended->trial != summary.optimized.trial)
    std::cout << ", optimiser's recommendation " << outcome_text(*end.recommended);
  std::cout << " after " << summary.trials << " trials";
  if (summary.failed_trials) {
    const wbtune::record::FailedTrialCounts& before = summary.failed_trials->before_first_success;
    std::cout << " (" << before.falls << " falls, " << before.qp_failures << " QP failures, " << before.other_failures
              << " other failures before the first success)";
  }
  std::cout << ", " << summary.wall_s << " s\n";
}

// The movie, then the report, which embeds it. The trials are already safe on disk: a movie or a
// report that cannot be made is a warning, not a failure.
void write_movie_and_report(const OptimizeArgs& args) {
  if (!args.no_movie) {
    try {
      const auto movie = wbtune::report::write_movie(args.out, std::filesystem::path(args.out) / wbtune::report::kNominalVsOptimisedMovie);
      std::cout << "optimize: movie " << movie.file.string() << " (" << movie.frames << " frames, " << movie.wall_s << " s)\n";
    } catch (const wbtune::Error& e) {
      std::cerr << "optimize: the movie could not be written: " << e.what() << "\n";
    }
  }
  if (!args.no_report) {
    try {
      const wbtune::report::ReportResult report = wbtune::report::write_report(args.out);
      for (const std::string& warning : report.warnings) std::cerr << "optimize: report warning: " << warning << "\n";
      std::cout << "optimize: report " << report.html.string() << "\n";
    } catch (const wbtune::Error& e) {
      std::cerr << "optimize: the report could not be written: " << e.what() << "\n";
    }
  }
}

void add_optimize_options(CLI::App& app, OptimizeArgs& args) {
  app.add_option("scenario", args.scenario, "Scenario YAML file")->required();
  app.add_option("--out", args.out, "Output directory (trials.jsonl, CSV logs, figures, report.html)")->required();
  app.add_option("--preset", args.preset,
                 "BO preset: " + wbtune::joined(wbtune::optimizers::preset_names()) + " (overrides the scenario)")
      ->check(CLI::IsMember(wbtune::optimizers::preset_names()));
  app.add_option("--optimizer", args.optimizer,
                 "Optimiser (overrides the scenario), one of:" + wbtune::optimizers::optimizer_names_help())
      ->check(CLI::IsMember(wbtune::optimizers::optimizer_names()));
  app.add_option("--max-trials", args.max_trials, "Maximum optimisation trials after the nominal one")
      ->check(wbtune::cli::whole_number(1, 100000));
  app.add_option("--parallel", args.parallel,
                 "Trials at a time, each in its own worker process (under mpirun: on the MPI ranks); the optimiser "
                 "proposes batches of up to N points (BO: constant liar; CMA-ES: its generation; NLopt: one at a time)")
      ->check(wbtune::cli::whole_number(1, 100000));
  app.add_option("--seed", args.seed, "Random seed (overrides the scenario)")
      ->check(wbtune::cli::whole_number(0, std::numeric_limits<long long>::max()));
  app.add_flag("--no-report", args.no_report, "Do not write the figures and report.html");
  app.add_flag("--no-movie", args.no_movie, "Do not render nominal_vs_optimised.mp4 (needs ffmpeg)");
  app.add_flag("--resume", args.resume,
               "Continue the interrupted run in --out from its trials.jsonl (same scenario, optimizer, preset, seed)");
  app.add_flag("--overwrite", args.overwrite,
               "Clear the previous run in --out first (a non-empty --out is refused otherwise)")
      ->excludes("--resume");
  app.add_option("--trial-command", args.trial_command,
                 "Run every trial with this program instead of wbtune's own rollout (a robot, another simulator): "
                 "placeholders {reference} {reference_csv} {log} {qpos} {trial} {trial_id} {scenario}; "
                 "docs/external-trials.md");
  app.add_option("--trial-timeout", args.trial_timeout,
                 "Seconds a trial program may take before it is killed and the trial fails (default 600)")
      ->check(CLI::PositiveNumber);
  app.add_option("--trial-attempts", args.trial_attempts,
                 "Runs of a trial whose program fails or whose log is refused, in all, before the run stops (default 3)")
      ->check(wbtune::cli::whole_number(1, 100));
  app.add_option("--experience", args.experience,
                 "Experience store (SQLite, created when absent): start from what earlier runs of this scenario learned in other "
                 "contexts, and add this run's trials to it (docs/experience.md)");
  app.add_flag("--experience-read-only", args.experience_read_only, "Learn from --experience but do not add this run's trials");
  app.add_option("--warm-trials", args.warm_trials,
                 "Trials the experience model proposes before the optimiser takes over, if none succeeds (default 5)")
      ->check(wbtune::cli::whole_number(0, 1000));
  wbtune::cli::add_context_option(app, args.context);
}

// Under mpirun every rank runs this command: rank 0 optimises, the others run its trials.
// Null when not started by mpirun.
std::unique_ptr<wbtune::parallel::MpiWorld> join_mpi(const OptimizeArgs& args) {
  std::unique_ptr<wbtune::parallel::MpiWorld> world = wbtune::parallel::join_mpi_job(
      "the whole optimisation", "local worker processes (--parallel " + std::to_string(args.parallel) + ")", &std::cout);
  if (world && args.parallel < 2)
    throw wbtune::Error("optimize: mpirun started " + std::to_string(world->size()) +
                        " ranks, but --parallel is 1, so all but one would idle: give --parallel " +
                        std::to_string(world->size()) + " (trials per batch), or run without mpirun");
  return world;
}

// The command line's overrides; what it leaves unset the scenario decides.
wbtune::optim::TaskOptimizationOptions task_options(const OptimizeArgs& args, wbtune::parallel::MpiWorld* world) {
  wbtune::optim::TaskOptimizationOptions options;
  options.parallel = args.parallel;
  options.mpi = world;
  options.out_dir = args.out;
  if (!args.preset.empty()) options.preset = args.preset;
  if (!args.optimizer.empty()) options.optimizer = args.optimizer;
  if (args.max_trials > 0) options.max_trials = args.max_trials;
  if (args.seed >= 0) options.seed = static_cast<std::uint64_t>(args.seed);
  options.progress = &std::cout;
  options.resume = args.resume;
  options.overwrite = args.overwrite;
  if (args.experience_read_only && args.experience.empty()) throw wbtune::Error("--experience-read-only needs --experience FILE");
  if (!args.experience.empty())
    options.experience = wbtune::optim::ExperienceOptions{args.experience, !args.experience_read_only, {args.warm_trials, 0.05}};
  return options;
}

// The trial program of --trial-command; null for wbtune's own rollout.
std::unique_ptr<wbtune::execution::TrialExecutor> trial_executor(const OptimizeArgs& args) {
  if (args.trial_command.empty()) return nullptr;
  return std::make_unique<wbtune::execution::CommandExecutor>(
      wbtune::execution::CommandSettings{args.trial_command, args.trial_timeout, args.trial_attempts});
}

void run_optimize(const OptimizeArgs& args) {
  const wbtune::scenario::TrialRunner runner(wbtune::cli::load_in_context(args.scenario, args.context));
  const std::unique_ptr<wbtune::execution::TrialExecutor> executor = trial_executor(args);
  const std::unique_ptr<wbtune::parallel::MpiWorld> world = join_mpi(args);
  if (world && world->rank() != 0) {
    world->serve([&runner](const std::string& item) { return wbtune::optim::run_trial_item_text(runner, item); });
    return;
  }
  wbtune::optim::TaskOptimizationOptions options = task_options(args, world.get());
  options.executor = executor.get();
  catch_stop_signals();
  const wbtune::record::RunSummary summary = wbtune::optim::optimize_task(runner, options);
  const bool already_finished = summary.already_finished;  // its movie and report are there
  print_outcome(summary);
  if (summary.optimisation->interrupted) wbtune::cli::exit_status() = wbtune::cli::kExitInterrupted;
  if (!already_finished) write_movie_and_report(args);
  std::cout << "optimize: results in " << args.out << "\n";
}

const wbtune::cli::RegisterCommand optimize_command{{
    "", "optimize", "Optimise a scenario's trajectory waypoints until the task succeeds (paper Algorithm 1)",
    [](CLI::App& app) {
      static OptimizeArgs args;
      add_optimize_options(app, args);
      app.callback([] { run_optimize(args); });
    }}};

}  // namespace
