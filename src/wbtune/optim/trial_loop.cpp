#include "wbtune/optim/trial_loop.hpp"

#include "wbtune/common/wall_clock.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/experience/warm_start_optimizer.hpp"
#include "wbtune/optim/run_output.hpp"
#include "wbtune/optim/run_resume.hpp"
#include "wbtune/optim/trial_batch.hpp"
#include "wbtune/optim/trial_score.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <ostream>

namespace wbtune::optim {

namespace {

using Clock = WallClock;
using optimizers::Optimizer;
using optimizers::Suggestion;
using record::TrialRecord;

Eigen::Map<const Eigen::VectorXd> as_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

bool failed(const TrialRecord& t) { return t.failure.has_value(); }

// Runs trial `index` at omega with its CSV logs in dir and scores it (with the fault the
// test seam forces into it, if any).
TrialRecord run_logged(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index, const std::string& dir,
                       cost::CostNormaliser& normaliser, const TaskOptimizationOptions* options = nullptr) {
  const scenario::FaultInjection fault =
      options && options->inject_fault ? options->inject_fault(index) : scenario::FaultInjection{};
  return run_trial(runner, omega, index, dir, normaliser, fault, options ? executor_of(*options) : execution::in_process_executor());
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
        if (!step(i)) break;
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
  // One trial; false (nothing run) when the optimiser says its suggestion is not worth a trial.
  // Only once the task has succeeded: before that, the model has not found what it is looking
  // for, whatever it expects, and BO's fallback (the most uncertain point) searches on.
  bool step(int i) {
    const auto update_start = Clock::now();
    const Eigen::VectorXd omega = optimizer_.suggest();
    const double update_s = seconds_since(update_start);
    if (trials_to_success_) stop_reason_ = optimizer_.stop_before_running();
    if (!stop_reason_.empty()) {
      stopped_before_running_ = true;
      return false;
    }
    const std::optional<double> confidence = optimizer_.confidence();
    const std::optional<double> risk = optimizer_.predicted_failure_probability();
    const bool bound_met = optimizer_.met_safety_bound();
    if (std::optional<TrialRecord> logged = read_back(omega, i)) {
      restore_scalings(*logged);
      keep(std::move(*logged));
    } else {
      TrialRecord t = run_logged(runner_, omega, i, options_.out_dir, normaliser_, &options_);
      t.bo_update_s = update_s;
      t.confidence = confidence;
      t.predicted_failure_probability = risk;
      if (risk) t.safety_bound_met = bound_met;
      log_and_keep(std::move(t));
    }
    observe_new_trials();
    return true;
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
    const BatchSetup setup{&runner_, options_.out_dir, options_.inject_fault, options_.mpi, &executor_of(options_)};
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
      optimizer_.observe_facts(as_vector(t.omega), experience::trial_facts(t));
      if (t.success && !trials_to_success_) trials_to_success_ = t.trial;
    }
  }

  void keep(TrialRecord t) {
    sim_seconds_ += t.sim_s;
    rollout_seconds_ += t.rollout_wall_s;
    trials_.push_back(std::move(t));
  }

  void log_and_keep(TrialRecord t) {
    log_.append(t);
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
    // A trial another program ran (a robot) is not run again for its logs: they are its own.
    if (executor_of(options_).reruns_are_free() && !logs_complete(trial_stem(options_.out_dir, i), t, runner_.scenario().control_period)) {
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
  TrialRecordLog log_;
  cost::CostNormaliser normaliser_;
  const std::vector<std::string> names_;
  std::vector<TrialRecord> trials_;
  double sim_seconds_ = 0.0, rollout_seconds_ = 0.0;
  std::optional<int> trials_to_success_;
  std::string stop_reason_;
  bool stopped_before_running_ = false;  // by the optimiser's own rule on its next suggestion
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
  summary.failed_trials = record::count_failed_trials(trials_, trials_to_success_);
  // A suggestion stopped before it ran is no trial: the confidence is that of the last one run.
  summary.confidence = stopped_before_running_ && !trials_.empty() ? trials_.back().confidence : optimizer_.confidence();
  summary.converged = stop_reason_.find("confidence") != std::string::npos || stopped_before_running_ || nominal.success;
  summary.sim_s = sim_seconds_;
  summary.rollout_wall_s = rollout_seconds_;
  summary.rollout_realtime_factor = rollout_seconds_ > 0 ? sim_seconds_ / rollout_seconds_ : 0.0;
  record::OptimizationEnd& end = summary.optimisation.emplace();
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

}  // namespace

std::vector<TrialRecord> run_trial_loop(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options,
                                        Optimizer& optimizer, const record::TrialLogFile& finished, int max_trials,
                                        record::RunSummary& summary) {
  TrialLoop loop(runner, options, optimizer, finished);
  loop.nominal(max_trials);
  if (!loop.nominal_succeeded() && !loop.interrupted()) {
    loop.optimise(max_trials);
    if (!loop.interrupted()) loop.settle();
  }
  loop.close_log();
  loop.outcome_summary(summary);
  return loop.trials();
}

}  // namespace wbtune::optim
