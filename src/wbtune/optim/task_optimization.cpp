#include "wbtune/optim/task_optimization.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/optim/results_folder.hpp"
#include "wbtune/optim/run_resume.hpp"
#include "wbtune/optim/trial_batch.hpp"
#include "wbtune/optim/trial_score.hpp"
#include "wbtune/record/run_info.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/surrogate_record.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/io/checked_file.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::vector<double> to_std(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

using io::CheckedFile;
using optimizers::Optimizer;
using optimizers::Suggestion;

// Appends one line per trial and flushes it, so a killed run loses at most the trial under way.
// Opened for a resumed run, it first rewrites the lines that were read back intact.
class TrialLog {
 public:
  TrialLog(const std::string& dir, const std::vector<std::string>& kept_lines = {})
      : out_((fs::path(dir) / "trials.jsonl").string(), CheckedFile::Mode::Truncate) {
    for (const std::string& line : kept_lines) out_.stream() << line << "\n";
    out_.flush();
  }
  // Throws Error naming the file and the system's reason when the line cannot be written.
  void append(const nlohmann::json& line) {
    out_.stream() << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    out_.flush();
  }
  void close() { out_.close(); }

 private:
  CheckedFile out_;
};

using record::TrialRecord;

Eigen::Map<const Eigen::VectorXd> as_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

bool failed(const TrialRecord& t) { return t.failure.has_value(); }

// A run with --parallel N > 1 proposes other points than a sequential one, so N is part of it
// (absent for N = 1, as in runs made before --parallel).
record::RunInfo run_identity(const scenario::TrialRunner& runner, const optimizers::OptimizerRequest& request, int parallel) {
  record::RunInfo identity;
  identity.scenario_file = runner.scenario().file;
  identity.optimizer = request.identity.name();
  identity.preset = request.identity.preset;
  identity.seed = request.seed;
  identity.omega_names = runner.variable_names();
  identity.parallel = parallel;
  return identity;
}

void print_progress(std::ostream* out, const TrialRecord& t, const std::vector<std::string>& names) {
  if (!out) return;
  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << "trial " << std::setw(2) << t.trial << (t.replay ? " (replay)" : "");
  if (t.batch) line << "  batch " << *t.batch;
  line << "  omega [";
  for (std::size_t i = 0; i < t.omega.size(); ++i) line << (i ? ", " : "") << names[i] << "=" << t.omega[i];
  line << "]  cost " << t.cost.objective << "  success " << (t.success ? "yes" : "no ") << "  goal error "
       << std::setprecision(3) << t.goal_error_m.value_or(std::numeric_limits<double>::quiet_NaN()) << " m";
  line << "  confidence ";
  if (t.confidence)
    line << std::setprecision(1) << *t.confidence << " %";
  else
    line << "-";
  line << std::setprecision(2) << "  " << t.rollout_wall_s + t.bo_update_s << " s";
  if (t.failure) line << "  [" << *t.failure << "]";
  *out << line.str() << std::endl;
}

// The omega components on the surrogate plot's axes: the scenario's, or the first two.
std::array<int, 2> surrogate_dims(const scenario::TrialRunner& runner, int dim) {
  const std::vector<int>& dims = runner.scenario().report.surrogate_dims;
  if (dims.size() != 2 || dims[0] < 0 || dims[1] < 0 || dims[0] >= dim || dims[1] >= dim || dims[0] == dims[1]) return {0, 1};
  return {dims[0], dims[1]};
}

// The optimiser's surrogate on a 61 x 61 grid over two omega components through `optimum`
// (surrogate.json, record/surrogate_record.hpp); nullopt for a one-component omega or an
// optimiser without a surrogate.
std::optional<record::SurrogateRecord> surrogate_record(const Optimizer& optimizer, const scenario::TrialRunner& runner,
                                                        const std::vector<TrialRecord>& trials, const Eigen::VectorXd& optimum) {
  const int dim = static_cast<int>(optimum.size());
  if (dim < 2) return std::nullopt;
  record::SurrogateRecord g;
  g.dims = surrogate_dims(runner, dim);
  const auto [dx, dy] = g.dims;
  const Eigen::VectorXd& lower = runner.bounds().lower;
  const Eigen::VectorXd& upper = runner.bounds().upper;
  constexpr int kSteps = 61;
  for (int i = 0; i < kSteps; ++i) {
    g.x.push_back(lower(dx) + (upper(dx) - lower(dx)) * i / (kSteps - 1));
    g.y.push_back(lower(dy) + (upper(dy) - lower(dy)) * i / (kSteps - 1));
  }
  Eigen::MatrixXd points = optimum.transpose().replicate(kSteps * kSteps, 1);
  for (int r = 0; r < kSteps; ++r)
    for (int c = 0; c < kSteps; ++c) {
      points(r * kSteps + c, dx) = g.x[static_cast<std::size_t>(c)];
      points(r * kSteps + c, dy) = g.y[static_cast<std::size_t>(r)];
    }
  Eigen::VectorXd mean, variance;
  if (!optimizer.predict(points, mean, variance)) return std::nullopt;
  const auto names = runner.variable_names();
  g.names = {names[static_cast<std::size_t>(dx)], names[static_cast<std::size_t>(dy)]};
  for (int r = 0; r < kSteps; ++r) {
    g.mean.emplace_back(mean.data() + r * kSteps, mean.data() + (r + 1) * kSteps);
    g.std.emplace_back();
    for (int c = 0; c < kSteps; ++c) g.std.back().push_back(std::sqrt(std::max(0.0, variance(r * kSteps + c))));
  }
  for (const TrialRecord& t : trials) {
    if (t.replay) continue;
    g.samples.push_back(t.omega);
    g.costs.push_back(t.cost.objective);
  }
  g.optimum = to_std(optimum);
  for (int i = 0; i < dim; ++i)
    if (i != dx && i != dy) g.slice_fixed[i] = optimum(i);
  return g;
}

// What every summary records of the scenario (record/run_summary.hpp).
record::RunSummary base_summary(const scenario::TrialRunner& runner) {
  const scenario::Scenario& s = runner.scenario();
  record::RunSummary summary;
  summary.scenario = s.name;
  summary.scenario_file = s.file;
  summary.scene_model = s.scene;
  summary.robot_model = s.robot_model;
  summary.robot_description = s.robot_description;
  summary.omega_names = runner.variable_names();
  summary.omega_units = runner.variable_units();
  summary.lower = to_std(runner.bounds().lower);
  summary.upper = to_std(runner.bounds().upper);
  summary.snapshot_times = s.report.snapshot_times;
  summary.camera = record::camera_from_json(s.report.camera, s.file, "report.camera");
  return summary;
}

// The files a run reads: a results folder must not be placed where one of them lives.
std::vector<std::string> input_files(const scenario::Scenario& s) {
  std::vector<std::string> files{s.file, s.robot_model, s.scene};
  if (!s.robot_description.empty()) files.push_back(s.robot_description);
  return files;
}

// The best trial observed: a success before a failure, then the lower objective, then the earlier.
const TrialRecord& best_observed(const std::vector<TrialRecord>& trials) {
  const TrialRecord* best = &trials.front();
  for (const TrialRecord& t : trials)
    if ((t.success && !best->success) || (t.success == best->success && t.cost.objective < best->cost.objective))
      best = &t;
  return *best;
}

// Runs trial `index` at omega with its CSV logs in dir and scores it (with the fault the
// test seam forces into it, if any).
TrialRecord run_logged(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index, const std::string& dir,
                       cost::CostNormaliser& normaliser, const TaskOptimizationOptions* options = nullptr) {
  const scenario::FaultInjection fault =
      options && options->inject_fault ? options->inject_fault(index) : scenario::FaultInjection{};
  return run_trial(runner, omega, index, dir, normaliser, fault);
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

// Algorithm 1 on one results folder: every trial either read back from the log of a resumed
// run (checked against what the optimiser proposes now) or run, logged and reported.
class TrialLoop {
 public:
  TrialLoop(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options, Optimizer& optimizer,
            const record::TrialLogFile& finished)
      : runner_(runner), options_(options), optimizer_(optimizer), finished_(finished), log_(options.out_dir, finished.lines),
        normaliser_(runner.scenario().cost), names_(runner.variable_names()) {}

  // Algorithm 1, lines 1-3: the nominal trial. With --parallel N > 1 the optimiser may propose
  // up to N - 1 points to run beside it (Optimizer::suggest_alongside), batch 0; they are
  // logged even when the nominal trial succeeds (they ran).
  void nominal(int max_trials) {
    const Eigen::VectorXd omega = runner_.default_omega();
    std::vector<Suggestion> batch{{omega, std::nullopt}};
    double update_s = 0.0;
    if (options_.parallel > 1) {
      const auto update_start = Clock::now();
      for (Suggestion& s : optimizer_.suggest_alongside(omega, std::min(options_.parallel - 1, max_trials)))
        batch.push_back(std::move(s));
      update_s = seconds_since(update_start);
    }
    if (batch.size() > 1) {
      try {
        run_together(0, batch, 0, update_s);
      } catch (const Interrupted& e) {
        if (trials_.empty()) throw;  // the nominal trial did not finish: nothing did
        interrupted_ = true;
        stop_reason_ = e.what();
        observe_new_trials();  // the surrogate drawn for the summary knows what finished
      }
    } else if (std::optional<TrialRecord> logged = read_back(omega, 0)) {
      restore_scalings(*logged);
      keep(std::move(*logged));
    } else {
      TrialRecord t = run_logged(runner_, omega, 0, options_.out_dir, normaliser_, &options_);
      if (options_.parallel > 1) t.batch = 0;
      log_and_keep(std::move(t));
    }
    if (trials_.front().success) {
      trials_to_success_ = 0;
      stop_reason_ = "the nominal trial succeeded: nothing to optimise";
    }
  }

  // Lines 6-12: update the optimiser, ask for omega*, execute it, score it; until it stops,
  // max_trials are spent or a stop is requested.
  void optimise(int max_trials) {
    observe_new_trials();
    for (int i = static_cast<int>(trials_.size()); i <= max_trials;) try {
      if (stop_requested()) throw Interrupted("interrupted after trial " + std::to_string(i - 1) + " (continue with --resume)");
      if (options_.parallel > 1) {
        const auto update_start = Clock::now();
        const int wanted = std::min(options_.parallel, max_trials - i + 1);
        const std::vector<Suggestion> batch = optimizer_.suggest_batch(wanted);
        if (batches_ == 0 && wanted > 1 && batch.size() == 1 && options_.progress)
          *options_.progress << "optimize: " << optimizer_.name() << " proposes one point at a time (each of its steps "
                             << "needs the cost of the previous one): its trials run one after the other" << std::endl;
        run_together(i, batch, ++batches_, seconds_since(update_start));
        i += static_cast<int>(batch.size());
        observe_new_trials();
      } else {
        step(i);
        ++i;
      }
      stop_reason_ = optimizer_.stop_reason();
      if (!stop_reason_.empty()) break;
    } catch (const Interrupted& e) {  // in the trial under way or in the optimiser's step
      interrupted_ = true;
      stop_reason_ = e.what();
      break;
    }
    if (stop_reason_.empty()) stop_reason_ = "reached the maximum of " + std::to_string(max_trials) + " trials";
  }

  // Line 13: the optimiser's recommendation, replayed unless that exact omega already ran.
  void settle() {
    try {
      const Eigen::VectorXd best = optimizer_.recommendation();
      const auto same = std::find_if(trials_.begin(), trials_.end(), [&](const TrialRecord& t) {
        return (as_vector(t.omega) - best).cwiseAbs().maxCoeff() < 1e-12;
      });
      if (same != trials_.end()) {
        recommended_ = static_cast<std::size_t>(same - trials_.begin());
        return;
      }
      const int index = static_cast<int>(trials_.size());
      if (std::optional<TrialRecord> logged = read_back(best, index)) {
        keep(std::move(*logged));
      } else {
        TrialRecord replay = run_logged(runner_, best, index, options_.out_dir, normaliser_, &options_);
        replay.replay = true;
        if (options_.parallel > 1) replay.batch = batches_ + 1;
        log_and_keep(std::move(replay));
      }
      recommended_ = trials_.size() - 1;
    } catch (const Interrupted& e) {
      interrupted_ = true;
      stop_reason_ = std::string(e.what()) + ", while the optimiser's recommendation was being found or replayed";
    }
  }

  void close_log() { log_.close(); }
  bool nominal_succeeded() const { return trials_.front().success; }
  bool interrupted() const { return interrupted_; }
  const std::vector<TrialRecord>& trials() const { return trials_; }

  // The summary's fields about the trials (optimize_task adds the run's).
  void outcome_summary(record::RunSummary& summary) const;

 private:
  // Trial i: the optimiser's suggestion, read back from the log or run.
  void step(int i) {
    const auto update_start = Clock::now();
    const Eigen::VectorXd omega = optimizer_.suggest();
    const double update_s = seconds_since(update_start);
    const std::optional<double> confidence = optimizer_.confidence();
    if (std::optional<TrialRecord> logged = read_back(omega, i)) {
      restore_scalings(*logged);
      keep(std::move(*logged));
    } else {
      TrialRecord t = run_logged(runner_, omega, i, options_.out_dir, normaliser_, &options_);
      t.bo_update_s = update_s;
      t.confidence = confidence;
      log_and_keep(std::move(t));
    }
    observe_new_trials();
  }

  // Trials i, i + 1, ... of batch `number` (--parallel N > 1), proposed together: those already
  // in the log read back, the rest run at the same time (trial_batch.hpp) and scored here in
  // trial order, each logged as soon as the trials before it are. Throws Interrupted when the
  // batch ended early (a stop request, a worker that died twice): its finished prefix is logged.
  void run_together(int i, const std::vector<Suggestion>& batch, int number, double update_s) {
    const int size = static_cast<int>(batch.size());
    int k = 0;
    for (; k < size; ++k) {
      std::optional<TrialRecord> logged = read_back(batch[static_cast<std::size_t>(k)].omega, i + k);
      if (!logged) break;
      if (i + k == 0) restore_scalings(*logged);
      keep(std::move(*logged));
    }
    const auto log_trial = [&](int b, TrialRecord t) {
      t.bo_update_s = b == 0 ? update_s : 0.0;  // the batch's proposal, once
      t.confidence = batch[static_cast<std::size_t>(b)].confidence;
      t.batch = number;
      log_and_keep(std::move(t));
    };
    if (k == size) return;
    if (k + 1 == size && !options_.mpi) {
      // One trial left (the end of a CMA-ES generation, an NLopt method, a resumed batch): run
      // here, as without --parallel; no process to start (and none forked from NLopt's thread).
      log_trial(k, run_logged(runner_, batch.back().omega, i + k, options_.out_dir, normaliser_, &options_));
      return;
    }
    std::vector<Eigen::VectorXd> to_run;
    for (int b = k; b < size; ++b) to_run.push_back(batch[static_cast<std::size_t>(b)].omega);
    const BatchSetup setup{&runner_, options_.out_dir, options_.inject_fault, options_.mpi};
    const BatchOutcome outcome = run_batch(setup, i + k, to_run, [&](int r, scenario::TrialOutcome& trial) {
      worker_rollout_s_ += trial.wall_time;
      log_trial(k + r, score_into_record(runner_, i + k + r, trial, normaliser_));
    });
    worker_overhead_s_ += outcome.overhead_s;
    parallel_trials_ += outcome.finished;
    if (!outcome.stopped.empty()) throw Interrupted(outcome.stopped);
  }

  // The optimiser observes, in order, the trials it has not seen yet (a batch's, once all ran).
  void observe_new_trials() {
    for (; observed_ < trials_.size(); ++observed_) {
      const TrialRecord& t = trials_[observed_];
      optimizer_.observe_trial(as_vector(t.omega), t.cost.objective, failed(t));
      if (t.success && !trials_to_success_) trials_to_success_ = t.trial;
    }
  }

  void keep(TrialRecord t) {
    sim_seconds_ += t.sim_s;
    rollout_seconds_ += t.rollout_wall_s;
    trials_.push_back(std::move(t));
  }

  void log_and_keep(TrialRecord t) {
    log_.append(to_json(t));
    print_progress(options_.progress, t, names_);
    keep(std::move(t));
    if (options_.on_trial) options_.on_trial(trials_.back());
  }

  // Trial i from the log when it is there (else nullopt: run it). A logged trial whose CSV logs
  // are missing or cut short (a full disk, a kill) is run again to rewrite them; the same omega
  // gives the same trial, which is checked.
  std::optional<TrialRecord> read_back(const Eigen::VectorXd& omega, int i) {
    if (i >= static_cast<int>(finished_.records.size())) return std::nullopt;
    const TrialRecord& t = finished_.records[static_cast<std::size_t>(i)];
    const std::string log_file = options_.out_dir + "/trials.jsonl: trial " + std::to_string(i);
    if ((as_vector(t.omega) - omega).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + omega.cwiseAbs().maxCoeff()))
      throw Error(log_file + " does not match what the optimiser proposes now; was the run made with another build or scenario?");
    if (!logs_complete(trial_stem(options_.out_dir, i), t, runner_.scenario().control_period)) {
      const TrialRecord again = run_logged(runner_, omega, i, options_.out_dir, normaliser_, &options_);
      if (std::abs(again.cost.objective - t.cost.objective) > 1e-9 * (1.0 + std::abs(t.cost.objective)))
        throw Error(log_file + " run again to rewrite its CSV logs cost " + number_text(again.cost.objective) +
                    ", the log says " + number_text(t.cost.objective));
      if (options_.progress)
        *options_.progress << "resume: the CSV logs of trial " << i << " were missing or short; rewritten" << std::endl;
    }
    return t;
  }

  // The first replayed trial that has first-trial scalings gives them back to the normaliser.
  void restore_scalings(const TrialRecord& t) {
    const record::CostScalings& c = t.cost_scalings;
    if (!normaliser_.has_scalings() && c.first_trial_max_energy && c.first_trial_total)
      normaliser_.restore({*c.first_trial_max_energy, *c.first_trial_total});
  }

  const scenario::TrialRunner& runner_;
  const TaskOptimizationOptions& options_;
  Optimizer& optimizer_;
  const record::TrialLogFile& finished_;
  TrialLog log_;
  cost::CostNormaliser normaliser_;
  const std::vector<std::string> names_;
  std::vector<TrialRecord> trials_;
  double sim_seconds_ = 0.0, rollout_seconds_ = 0.0;
  std::optional<int> trials_to_success_;
  std::string stop_reason_;
  bool interrupted_ = false;
  std::optional<std::size_t> recommended_;
  std::size_t observed_ = 0;         // trials_ the optimiser has observed
  int batches_ = 0;                  // batches proposed after the nominal trial's (--parallel)
  int parallel_trials_ = 0;          // trials run in worker processes or on ranks
  double worker_rollout_s_ = 0.0;    // their rollouts' wall time
  double worker_overhead_s_ = 0.0;   // their time beyond the rollouts (trial_batch.hpp)
};

void TrialLoop::outcome_summary(record::RunSummary& summary) const {
  const TrialRecord& nominal = trials_.front();
  summary.goal = nominal.goal_m;
  summary.nominal = record::outcome_of(nominal);
  // The result is the best trial observed (a success first, then the lowest cost), whatever
  // stopped the run; the optimiser's own recommendation is kept beside it.
  summary.optimized = record::outcome_of(best_observed(trials_));
  summary.trials = static_cast<int>(std::count_if(trials_.begin(), trials_.end(), [](const TrialRecord& t) { return !t.replay; }));
  summary.trials_to_success = trials_to_success_;
  summary.confidence = optimizer_.confidence();
  summary.converged = stop_reason_.find("confidence") != std::string::npos || nominal.success;
  summary.sim_s = sim_seconds_;
  summary.rollout_wall_s = rollout_seconds_;
  summary.rollout_realtime_factor = rollout_seconds_ > 0 ? sim_seconds_ / rollout_seconds_ : 0.0;
  record::OptimisationEnd& end = summary.optimisation.emplace();
  if (recommended_) end.recommended = record::outcome_of(trials_[*recommended_]);
  end.stop_reason = stop_reason_;
  end.interrupted = interrupted_;
  end.resumed_trials = static_cast<int>(finished_.records.size());
  if (options_.parallel > 1)
    end.parallel = record::ParallelRun{options_.parallel, options_.mpi ? "mpi_ranks" : "processes", batches_, parallel_trials_,
                                       worker_overhead_s_, worker_rollout_s_ > 0 ? worker_overhead_s_ / worker_rollout_s_ : 0.0};
  if (normaliser_.has_scalings())
    end.cost_scalings = {normaliser_.scalings().first_trial_max_energy, normaliser_.scalings().first_trial_total};
}

// For --resume: the finished trials of the run in the folder, or the summary of a run that
// had finished (then there is nothing to do). Otherwise records what the run is started with.
std::optional<record::RunSummary> start_or_resume(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options,
                                                  const optimizers::OptimizerRequest& request, int max_trials,
                                                  record::TrialLogFile& finished) {
  record::RunInfo identity = run_identity(runner, request, options.parallel);
  identity.inputs = input_hashes(runner.scenario());
  if (options.resume)
    return read_run_to_resume({options.out_dir, options.progress}, runner.scenario(), identity, max_trials, finished);
  record::write_run_info(fs::path(options.out_dir) / "run.json", identity);
  return std::nullopt;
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
  // The optimiser first: one that cannot run on this scenario (the paper's grid beyond ~8
  // variables) is refused, naming the scenario file, before --out is touched.
  const optimizers::OptimizerRequest request = optimizer_request(runner, options);
  std::unique_ptr<optimizers::Optimizer> optimizer;
  try {
    optimizer = optimizers::make_optimizer(request);
  } catch (const Error& e) {
    throw Error(s.file + ": " + e.what());
  }
  const ResultsFolder folder({options.out_dir, "--out", options.resume, options.overwrite, input_files(s)});

  // A resumed run replays its finished trials instead of running them again.
  record::TrialLogFile finished;
  if (std::optional<record::RunSummary> done = start_or_resume(runner, options, request, max_trials, finished)) return *done;
  TrialLoop loop(runner, options, *optimizer, finished);
  loop.nominal(max_trials);
  if (!loop.nominal_succeeded() && !loop.interrupted()) {
    loop.optimise(max_trials);
    if (!loop.interrupted()) loop.settle();
  }
  loop.close_log();

  record::RunSummary summary = base_summary(runner);
  summary.preset = request.identity.preset;
  summary.optimizer = request.identity.name();
  loop.outcome_summary(summary);
  summary.optimisation->seed = request.seed;
  if (!loop.nominal_succeeded()) {
    const Eigen::VectorXd optimum = as_vector(best_observed(loop.trials()).omega);
    if (const auto surrogate = surrogate_record(*optimizer, runner, loop.trials(), optimum))
      record::write_surrogate_record(fs::path(options.out_dir) / "surrogate.json", *surrogate);
  }
  summary.wall_s = seconds_since(wall_start);
  record::write_run_summary(fs::path(options.out_dir) / "summary.json", summary);
  return summary;
}

void request_stop() { wbtune::request_stop(); }
bool stop_requested() { return wbtune::stop_requested(); }
void testing_clear_stop() { wbtune::clear_stop_request(); }

record::RunSummary rollout_task(const scenario::TrialRunner& runner, const std::optional<Eigen::VectorXd>& omega,
                                const std::string& out_dir, std::ostream* progress, bool overwrite) {
  const auto wall_start = Clock::now();
  const scenario::Scenario& s = runner.scenario();
  const ResultsFolder folder({out_dir, "--out", false, overwrite, input_files(s)});
  TrialLog log(out_dir);
  const std::vector<std::string> names = runner.variable_names();
  cost::CostNormaliser normaliser(runner.scenario().cost);
  const TrialRecord t = run_logged(runner, omega.value_or(runner.default_omega()), 0, out_dir, normaliser);
  log.append(to_json(t));
  log.close();
  print_progress(progress, t, names);
  record::RunSummary summary = base_summary(runner);
  summary.optimizer = "rollout";
  summary.goal = t.goal_m;
  summary.nominal = record::outcome_of(t);
  summary.optimized = record::outcome_of(t);
  summary.trials = 1;
  if (t.success) summary.trials_to_success = 0;
  summary.sim_s = t.sim_s;
  summary.rollout_wall_s = t.rollout_wall_s;
  summary.rollout_realtime_factor = t.rollout_wall_s > 0 ? t.sim_s / t.rollout_wall_s : 0.0;
  summary.wall_s = seconds_since(wall_start);
  record::write_run_summary(fs::path(out_dir) / "summary.json", summary);
  return summary;
}

}  // namespace wbtune::optim
