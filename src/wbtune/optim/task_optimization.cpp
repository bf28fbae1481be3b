#include "wbtune/optim/task_optimization.hpp"

#include "wbtune/common/wall_clock.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/optim/results_folder.hpp"
#include "wbtune/optim/run_output.hpp"
#include "wbtune/optim/run_resume.hpp"
#include "wbtune/optim/trial_loop.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/record/run_info.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/surrogate_record.hpp"

#include <chrono>
#include <filesystem>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

using Clock = WallClock;

// A run with --parallel N > 1 proposes other points than a sequential one, so N is part of it
// (absent for N = 1, as in runs made before --parallel).
// So is the route of trials run outside wbtune (execution/trial_executor.hpp).
record::RunInfo run_identity(const scenario::TrialRunner& runner, const optimizers::OptimizerRequest& request, int parallel,
                             const execution::TrialExecutor& executor) {
  record::RunInfo identity;
  identity.scenario_file = runner.scenario().file;
  identity.optimizer = request.identity.name();
  identity.preset = request.identity.preset;
  identity.seed = request.seed;
  identity.omega_names = runner.variable_names();
  identity.parallel = parallel;
  identity.trials_run_by = executor.route();
  identity.context = runner.scenario().context.by_name();
  return identity;
}

// What the optimiser is asked for, from the scenario and the command's overrides.
optimizers::OptimizerRequest optimizer_request(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options) {
  const scenario::Scenario& s = runner.scenario();
  optimizers::OptimizerIdentity identity;
  try {
    identity = optimizers::identify_optimizer(with_overrides(s.optimisation.optimizer, options.optimizer, options.preset));
  } catch (const optimizers::OptimizerChoiceError& e) {
    using Part = optimizers::OptimizerChoiceError::Part;
    throw Error((e.part() == Part::name ? "--optimizer: " : e.part() == Part::preset ? "--preset: " : "") + std::string(e.what()));
  }
  const optimizers::OptimizerRequest request = runner.optimizer_request(identity, options.seed.value_or(s.optimisation.seed));
  return request;
}

// For --resume: the finished trials of the run in the folder, or the summary of a run that
// had finished (then there is nothing to do). Otherwise records what the run is started with.
std::optional<record::RunSummary> start_or_resume(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options,
                                                  const optimizers::OptimizerRequest& request, int max_trials,
                                                  record::TrialLogFile& finished,
                                                  const std::optional<record::RunExperience>& experience) {
  record::RunInfo identity = run_identity(runner, request, options.parallel, executor_of(options));
  identity.inputs = input_hashes(runner.scenario());
  identity.experience = experience;
  if (options.resume)
    return read_run_to_resume({options.out_dir, options.progress}, runner.scenario(), identity, max_trials, finished);
  record::write_run_info(fs::path(options.out_dir) / "run.json", identity);
  return std::nullopt;
}

// What run.json says of the store a resumed run began with; none for a new run. A run begun
// without --experience, or with another store, is refused by the identity check that follows.
std::optional<record::RunExperience> resumed_experience(const TaskOptimizationOptions& options) {
  if (!options.resume) return std::nullopt;
  const fs::path run_file = fs::path(options.out_dir) / "run.json";
  if (!fs::exists(run_file)) return std::nullopt;  // nothing to resume: the results folder says so
  const record::RunInfo started = record::read_run_info(run_file);
  if (!started.experience || started.experience->store != options.experience->store) return std::nullopt;
  return started.experience;
}

// The run's row in the store and what run.json records of it. A resume whose run.json names
// no such store gets no row: the identity check refuses it next, naming the store.
std::optional<record::RunExperience> record_experience(ExperienceLink* experience, const TaskOptimizationOptions& options,
                                                       const optimizers::OptimizerRequest& request, const scenario::Scenario& s) {
  if (!experience) return std::nullopt;
  if (options.resume && !experience->resumed()) return record::RunExperience{options.experience->store, 0, 0};
  const fs::path out = fs::path(options.out_dir).lexically_normal();
  return experience->begin({out.filename().string(), request.identity.name(), request.seed,
                            {s.context.values.data(), s.context.values.data() + s.context.values.size()},
                            fs::absolute(out).lexically_normal().string()});
}

// The options the trial loop runs with: with a store, each finished trial goes to it first.
TaskOptimizationOptions with_store_sink(const TaskOptimizationOptions& options, ExperienceLink* experience) {
  TaskOptimizationOptions loop_options = options;
  if (experience)
    loop_options.on_trial = [experience, user = options.on_trial](const record::TrialRecord& trial) {
      experience->keep(trial);
      if (user) user(trial);
    };
  return loop_options;
}

}  // namespace

record::RunSummary optimize_task(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options) {
  const auto wall_start = Clock::now();
  const scenario::Scenario& s = runner.scenario();
  const int max_trials = options.max_trials.value_or(s.optimisation.max_trials);
  if (max_trials < 1) throw Error("--max-trials must be >= 1, got " + std::to_string(max_trials));
  if (options.parallel < 1) throw Error("--parallel must be >= 1, got " + std::to_string(options.parallel));
  if (options.parallel > max_trials)
    throw Error("--parallel " + std::to_string(options.parallel) + " is larger than the budget of " +
                std::to_string(max_trials) + " trials (--max-trials): no batch could be that wide");
  if (options.executor && options.mpi)
    throw Error("a trial program (--trial-command) runs the trials of this process and its workers, not of MPI ranks: run "
                "without mpirun (--parallel N starts N programs at a time)");
  if (options.executor && options.inject_fault && !options.executor->takes_faults())
    throw Error("faults are forced into wbtune's own rollouts only, not into trials a program outside wbtune runs");
  // The optimiser first: one that cannot run on this scenario (the paper's grid beyond ~8
  // variables) is refused, naming the scenario file, before --out is touched.
  const optimizers::OptimizerRequest request = optimizer_request(runner, options);
  std::unique_ptr<optimizers::Optimizer> optimizer;
  try {
    optimizer = optimizers::make_optimizer(request);
  } catch (const Error& e) {
    throw Error(s.file + ": " + e.what());
  }
  // The store next: one refused (another scenario's, damaged, locked) leaves --out untouched.
  std::optional<ExperienceLink> experience;
  if (options.experience) {
    experience.emplace(*options.experience, runner, request.seed, options.progress, resumed_experience(options));
    optimizer = experience->wrap(std::move(optimizer));
  }
  const ResultsFolder folder({options.out_dir, "--out", options.resume, options.overwrite, input_files(s)});
  ExperienceLink* link = experience ? &*experience : nullptr;
  const std::optional<record::RunExperience> run_experience = record_experience(link, options, request, s);

  // A resumed run replays its finished trials instead of running them again.
  record::TrialLogFile finished;
  if (std::optional<record::RunSummary> done = start_or_resume(runner, options, request, max_trials, finished, run_experience))
    return *done;
  record::RunSummary summary = base_summary(runner);
  summary.preset = request.identity.preset;
  summary.optimizer = request.identity.name();
  summary.trials_run_by = executor_of(options).route();
  summary.context = s.context.by_name();
  if (experience) summary.experience = record::RunSummary::Experience{options.experience->store, static_cast<int>(experience->trials_used())};
  const std::vector<record::TrialRecord> trials =
      run_trial_loop(runner, with_store_sink(options, link), *optimizer, finished, max_trials, summary);
  if (experience && options.progress && !experience->missed_warning().empty()) *options.progress << experience->missed_warning() << "\n";
  summary.optimisation->seed = request.seed;
  if (!trials.front().success) {
    const std::vector<double>& best = best_observed(trials).omega;
    const Eigen::VectorXd optimum = Eigen::Map<const Eigen::VectorXd>(best.data(), static_cast<Eigen::Index>(best.size()));
    if (const auto surrogate = surrogate_record(*optimizer, runner, trials, optimum))
      record::write_surrogate_record(fs::path(options.out_dir) / "surrogate.json", *surrogate);
  }
  summary.wall_s = seconds_since(wall_start);
  record::write_run_summary(fs::path(options.out_dir) / "summary.json", summary);
  return summary;
}

void request_stop() { wbtune::request_stop(); }
bool stop_requested() { return wbtune::stop_requested(); }
void testing_clear_stop() { wbtune::clear_stop_request(); }

}  // namespace wbtune::optim
