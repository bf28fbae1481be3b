#pragma once
// The paper's Algorithm 1 around a scenario: run the nominal trial; if it failed, let the
// optimiser propose omegas and run them until it is confident (or out of trials); then settle
// on its recommendation. Everything is written to the output directory as it happens:
//   trials.jsonl           one JSON object per finished trial, appended and flushed (its
//                          form: record/trial_record.hpp, read back by --resume the same way)
//   trial_NNNN.csv         the trial's time series (reference, actual, torques, task errors;
//                          columns: common/trial_log_columns.hpp)
//   trial_NNNN_qpos.csv    the scene's qpos per control step (for rendering snapshots)
//   surrogate.json         the surrogate mean/std on a 2-D grid (BO only; its form:
//                          record/surrogate_record.hpp)
//   run.json               what the run was started with, checked on --resume
//                          (record/run_info.hpp)
//   summary.json           the outcome, written last (record/run_summary.hpp): "optimized" is
//                          the best trial observed (a success first, then the lowest cost),
//                          "recommended" the optimiser's own recommendation (null when the run
//                          was interrupted)
// The folder is made safe first (results_folder.hpp: refused when dangerous or holding another
// run, locked for the run), every file is written without following links and every write is
// checked (an Error names the file and the system's reason). The loop itself is
// trial_loop.hpp, the files beside the trials run_output.hpp; `wbtune rollout` is rollout_task.hpp.
#include "wbtune/execution/trial_executor.hpp"
#include "wbtune/optim/experience_link.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/fault_injection.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace wbtune::parallel {
class MpiWorld;
}

namespace wbtune::optim {

struct TaskOptimizationOptions {
  std::string out_dir;
  std::optional<std::string> optimizer;  // overrides the scenario's choice
  std::optional<std::string> preset;
  std::optional<int> max_trials;
  std::optional<std::uint64_t> seed;
  std::ostream* progress = nullptr;      // one line per trial
  // Continue the run in out_dir from its trials.jsonl: finished trials are read back (a
  // half-written last line is dropped), fed to the optimiser again, checked against what it
  // suggests now, and the run goes on as if it had never stopped.
  bool resume = false;
  // Clear a previous run's results folder first (otherwise a non-empty folder is refused).
  bool overwrite = false;
  // Trials at a time (--parallel): with N > 1 the optimiser proposes batches of up to N points
  // (Optimizer::suggest_batch), run at the same time in worker processes, or on the ranks of
  // `mpi` when it is set (trial_batch.hpp); each trial's record names its batch. The nominal
  // trial runs alone first. Throws Error for N < 1 or N > the budget (max_trials).
  int parallel = 1;
  parallel::MpiWorld* mpi = nullptr;
  // Test seam (scenario/fault_injection.hpp): the fault forced into trial i, none when unset.
  // With parallel > 1 it is called in the worker process of trial i.
  std::function<scenario::FaultInjection(int trial)> inject_fault;
  // Who runs the trials (execution/trial_executor.hpp): null, wbtune's own rollout in this
  // process; e.g. a CommandExecutor for a program outside wbtune (not under MPI, and without
  // inject_fault, which only wbtune's own rollout takes).
  const execution::TrialExecutor* executor = nullptr;
  // Called with the trials.jsonl record of each trial run (not of those --resume reads back),
  // once it is logged; an exception it throws ends the run and propagates (the Python module).
  std::function<void(const record::TrialRecord& trial)> on_trial;
  // Learn from and add to an experience store (experience_link.hpp): the optimiser is warm-
  // started from the store's earlier trials, and the run's trials are appended as they finish.
  // run.json records the store, the trials learned from and the run's row, so that --resume
  // learns from the same trials (the store may have grown since) and replays the same suggestions.
  std::optional<ExperienceOptions> experience;
};

// The executor the options name, the in-process one when none.
inline const execution::TrialExecutor& executor_of(const TaskOptimizationOptions& options) {
  return options.executor ? *options.executor : execution::in_process_executor();
}

// Asks a running optimize_task to stop (e.g. from a SIGINT handler: it only sets an atomic
// flag, common/stop_request.hpp). The trial under way ends at its next control period and is
// not logged (its partial CSVs are removed; --resume runs it again), a BO step's grid search
// at its next block of points; the summary then says the run was interrupted. When the
// nominal trial was under way nothing has finished: optimize_task throws wbtune::Interrupted
// and writes no summary.
void request_stop();
bool stop_requested();
// Clears a stop request; for tests, which run several optimisations in one process.
void testing_clear_stop();

// Returns the summary (also written as summary.json). Throws Error for bad options or an
// unwritable output directory; failing trials are results, not errors. Resuming a run that
// finished returns its summary as read back, with already_finished set (not written).
record::RunSummary optimize_task(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options);

}  // namespace wbtune::optim
