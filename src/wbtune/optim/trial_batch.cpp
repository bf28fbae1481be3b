#include "wbtune/optim/trial_batch.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/io/checked_file.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/optim/trial_score.hpp"
#include "wbtune/parallel/mpi_pool.hpp"
#include "wbtune/parallel/process_pool.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) { return std::chrono::duration<double>(to - from).count(); }

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the trial's CSV log back");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void remove_logs(const std::string& dir, int index) { execution::remove_trial_logs(trial_stem(dir, index)); }

// The CSV logs a rank sent back, written into the results folder (rank 0 writes every file).
void write_inline_logs(const std::string& dir, int index, const InlineLogs& logs) {
  const auto write = [&](const char* suffix, const std::string& text) {
    io::CheckedFile out(trial_stem(dir, index) + suffix, io::CheckedFile::Mode::Truncate);
    out.stream() << text;
    out.close();
  };
  write(".csv", logs.csv);
  write("_qpos.csv", logs.qpos_csv);
}

TrialItem trial_item(const BatchSetup& setup, int index, const Eigen::VectorXd& omega, bool inline_logs) {
  return {index, std::vector<double>(omega.data(), omega.data() + omega.size()), setup.out_dir, inline_logs};
}

// What the worker of trial `index` sent back; an Error naming the trial when it is unreadable.
TrialItemResult result_of(const parallel::JobResult& result, int index) {
  return trial_item_result_from_text(result.value, "the result of trial " + std::to_string(index) + " from its worker");
}

// One batch over local worker processes: each trial in a child of its own, results handed on
// in order, a dead worker's trial started once more.
class LocalBatch {
 public:
  LocalBatch(const BatchSetup& setup, int first_index, const std::vector<Eigen::VectorXd>& omegas,
             const std::function<void(int, scenario::TrialOutcome&)>& on_finished)
      : setup_(setup), first_(first_index), omegas_(omegas), on_finished_(on_finished),
        scratch_("wbtune-workers-" + std::to_string(getpid()) + "-") {}
  ~LocalBatch() { stop_workers(); }  // before scratch_ goes

  BatchOutcome run() {
    for (int k = 0; k < static_cast<int>(omegas_.size()); ++k) start(k);
    while (!running_.empty() && !outcome_.interrupted) {
      if (stop_requested()) {
        interrupt();
        break;
      }
      if (!poll_all()) pause();
    }
    // The last workers may end in the same poll as the trial whose logging asked for the stop:
    // their trials are held, not handed on, and dropped here, so this too is a stop during the
    // first trial not logged (whatever the order in which the workers ended).
    if (outcome_.stopped.empty() && stop_requested() && outcome_.finished < static_cast<int>(omegas_.size())) interrupt();
    stop_workers();
    for (int k = outcome_.finished; k < static_cast<int>(omegas_.size()); ++k) remove_logs(setup_.out_dir, first_ + k);
    return outcome_;
  }

 private:
  struct Worker {
    parallel::ChildJob child;
    Clock::time_point started;
    int attempt = 1;
  };

  void start(int k, int attempt = 1) {
    const TrialItem item = trial_item(setup_, first_ + k, omegas_[static_cast<std::size_t>(k)], false);
    const scenario::TrialRunner& runner = *setup_.runner;
    const auto& fault = setup_.inject_fault;
    const execution::TrialExecutor& executor = *setup_.executor;
    const parallel::Job job = [&runner, &fault, &executor, item](int) {
      return to_text(run_trial_item(runner, item, fault, executor));
    };
    running_[k] = {parallel::start_child(job, first_ + k, scratch_.path(), "trial"), Clock::now(), attempt};
  }

  // Takes in every worker that ended; false when none did.
  bool poll_all() {
    bool any = false;
    for (auto it = running_.begin(); it != running_.end() && !outcome_.interrupted;) {
      std::optional<parallel::JobResult> result = parallel::poll_child(it->second.child);
      if (!result) {
        ++it;
        continue;
      }
      any = true;
      const int k = it->first;
      const Worker worker = it->second;
      it = running_.erase(it);
      take(k, worker, *result);
    }
    return any;
  }

  void take(int k, const Worker& worker, const parallel::JobResult& result) {
    const int index = first_ + k;
    if (const std::string& error = result.error; !result.ok()) {
      if (worker.attempt == 1) {
        std::fprintf(stderr, "optimize: trial %d: %s; starting it again in a new worker\n", index, error.c_str());
        start(k, 2);
        return;
      }
      // The trials before it may still finish and be logged; those after it are given up.
      stop("trial " + std::to_string(index) + " could not be run: " + error +
               ", in a second worker too; the trials before it are kept (continue with --resume)",
           false);
      for (auto it = running_.upper_bound(k); it != running_.end(); it = running_.erase(it)) parallel::stop_child(it->second.child);
      for (auto it = held_.upper_bound(k); it != held_.end();) it = held_.erase(it);
      return;
    }
    TrialItemResult trial = result_of(result, index);
    if (trial.interrupted) {
      stop("interrupted during trial " + std::to_string(index) + " (continue with --resume)", true);
      return;
    }
    held_[k] = {std::move(trial.outcome), seconds_between(worker.started, Clock::now())};
    hand_on();
  }

  // Every held outcome whose predecessors are all handed on, until a stop is requested (then
  // the rest are dropped, as the trials still running are).
  void hand_on() {
    for (auto it = held_.find(outcome_.finished); it != held_.end() && !stop_requested(); it = held_.find(outcome_.finished)) {
      auto [trial, worker_s] = std::move(it->second);
      held_.erase(it);
      outcome_.overhead_s += std::max(0.0, worker_s - trial.wall_time);
      on_finished_(outcome_.finished, trial);
      ++outcome_.finished;
    }
  }

  // A stop request ends the batch at the first trial not handed on.
  void interrupt() {
    stop("interrupted during trial " + std::to_string(first_ + outcome_.finished) + " (continue with --resume)", true);
  }

  // The first reason the batch stopped is the one reported.
  void stop(const std::string& why, bool interrupted) {
    if (outcome_.stopped.empty()) outcome_.stopped = why;
    outcome_.interrupted = outcome_.interrupted || interrupted;
  }

  void stop_workers() {
    for (auto& [k, worker] : running_) parallel::stop_child(worker.child);
    running_.clear();
  }

  static void pause() {
    const timespec delay{0, 1'000'000};  // 1 ms: a trial takes about a second
    nanosleep(&delay, nullptr);
  }

  const BatchSetup& setup_;
  const int first_;
  const std::vector<Eigen::VectorXd>& omegas_;
  const std::function<void(int, scenario::TrialOutcome&)>& on_finished_;
  const io::ScratchFolder scratch_;  // the workers' result files
  std::map<int, Worker> running_;
  std::map<int, std::pair<scenario::TrialOutcome, double>> held_;  // finished, waiting for an earlier trial
  BatchOutcome outcome_;
};

// One batch over the ranks of an MPI job: every item to a free rank, results in item order,
// logs sent back inline. The batch is finished before a stop request is honoured.
BatchOutcome run_on_ranks(const BatchSetup& setup, int first_index, const std::vector<Eigen::VectorXd>& omegas,
                          const std::function<void(int, scenario::TrialOutcome&)>& on_finished) {
  std::vector<std::string> items;
  for (std::size_t k = 0; k < omegas.size(); ++k)
    items.push_back(to_text(trial_item(setup, first_index + static_cast<int>(k), omegas[k], true)));
  BatchOutcome outcome;
  const scenario::TrialRunner& runner = *setup.runner;
  const auto started = Clock::now();
  double longest_rollout = 0.0;
  setup.mpi->run_items("trial", items, [&runner](const std::string& item) { return run_trial_item_text(runner, item); },
                       [&](int k, const parallel::JobResult& result) {
                         if (!outcome.stopped.empty()) return;
                         const int index = first_index + k;
                         if (!result.ok()) {
                           outcome.stopped = "trial " + std::to_string(index) + " could not be run: " + result.error +
                                             "; the trials before it are kept (continue with --resume)";
                           return;
                         }
                         TrialItemResult trial = result_of(result, index);
                         if (trial.interrupted) {
                           outcome.stopped = "interrupted during trial " + std::to_string(index) + " (continue with --resume)";
                           outcome.interrupted = true;
                           return;
                         }
                         if (!trial.logs)
                           throw Error("the result of trial " + std::to_string(index) +
                                       " from its worker has no CSV logs, which its item asked for inline");
                         write_inline_logs(setup.out_dir, index, *trial.logs);
                         longest_rollout = std::max(longest_rollout, trial.outcome.wall_time);
                         on_finished(k, trial.outcome);
                         ++outcome.finished;
                       });
  // The items ran side by side: the batch's wall time beyond its longest rollout, for each.
  outcome.overhead_s = outcome.finished * std::max(0.0, seconds_between(started, Clock::now()) - longest_rollout);
  return outcome;
}

}  // namespace

std::string trial_stem(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "trial_%04d", index);
  return (fs::path(dir) / name).string();
}

scenario::TrialOutcome run_trial_logs(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                                      const std::string& dir, const scenario::FaultInjection& fault,
                                      const execution::TrialExecutor& executor) {
  return executor.run(runner, omega, index, trial_stem(dir, index), fault);
}

record::TrialRecord score_into_record(const scenario::TrialRunner& runner, int index, scenario::TrialOutcome& outcome,
                                      cost::CostNormaliser& normaliser) {
  const TrialScore score = score_trial(outcome, normaliser, runner.scenario().termination.failure_cost);
  record::TrialRecord record = make_trial_record(index, outcome, score, runner.variable_names());
  record.context = runner.scenario().context.by_name();
  return record;
}

record::TrialRecord run_trial(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                              const std::string& dir, cost::CostNormaliser& normaliser, const scenario::FaultInjection& fault,
                              const execution::TrialExecutor& executor) {
  scenario::TrialOutcome outcome = run_trial_logs(runner, omega, index, dir, fault, executor);
  return score_into_record(runner, index, outcome, normaliser);
}

TrialItemResult run_trial_item(const scenario::TrialRunner& runner, const TrialItem& item,
                               const std::function<scenario::FaultInjection(int trial)>& inject_fault,
                               const execution::TrialExecutor& executor) {
  const Eigen::VectorXd omega = Eigen::Map<const Eigen::VectorXd>(item.omega.data(), static_cast<Eigen::Index>(item.omega.size()));
  // A rank writes its logs in a folder of its own and sends them back.
  std::optional<io::ScratchFolder> scratch;
  if (item.inline_logs) scratch.emplace("wbtune-rank-trial-" + std::to_string(getpid()) + "-");
  const std::string dir = scratch ? scratch->path().string() : item.dir;
  const scenario::FaultInjection fault = inject_fault ? inject_fault(item.trial) : scenario::FaultInjection{};
  TrialItemResult result;
  try {
    result.outcome = run_trial_logs(runner, omega, item.trial, dir, fault, executor);
  } catch (const Interrupted&) {
    result.interrupted = true;
    return result;
  }
  if (scratch)
    result.logs = InlineLogs{read_whole(trial_stem(dir, item.trial) + ".csv"), read_whole(trial_stem(dir, item.trial) + "_qpos.csv")};
  return result;
}

std::string run_trial_item_text(const scenario::TrialRunner& runner, const std::string& item) {
  return to_text(run_trial_item(runner, trial_item_from_text(item, "a trial item")));
}

BatchOutcome run_batch(const BatchSetup& setup, int first_index, const std::vector<Eigen::VectorXd>& omegas,
                       const std::function<void(int k, scenario::TrialOutcome& outcome)>& on_finished) {
  if (!setup.runner) throw Error("run_batch: no trial runner");
  if (omegas.empty()) return {};
  if (setup.mpi) return run_on_ranks(setup, first_index, omegas, on_finished);
  LocalBatch batch(setup, first_index, omegas, on_finished);
  return batch.run();
}

}  // namespace wbtune::optim
