#pragma once
// The trials of one batch (`optimize --parallel N`) run at the same time, each in a worker
// process of its own: forked children of this process (parallel/process_pool.hpp), or, under
// `mpirun` with MPI built in, the ranks of the MPI job (parallel/mpi_pool.hpp).
//
// A worker runs one trial from a description (a TrialItem, trial_item.hpp: index, omega, where
// its CSV logs go) and returns its outcome (a TrialItemResult: scenario::TrialOutcome, bit for
// bit), so that the same job runs in a local child and on a remote rank; the caller scores the outcomes in trial order,
// exactly as one process running them one after the other would (the nominal trial, scored
// first, sets the cost scalings of every later one, even of those that ran beside it). A local child writes the
// CSV logs straight into the results folder; a rank, whose file system may be another host's,
// sends their text back and the caller writes them (rank 0 alone writes files).
//
// Results are handed on in the batch's order as soon as every trial before them has finished,
// so trials.jsonl is in the same order whatever finishes first, and a run killed mid-batch has
// logged a prefix of it. The batch ends early, with the trials after the finished prefix not
// logged (their partial CSV logs removed; --resume runs them again), when:
//   - a stop is requested (common/stop_request.hpp): the workers still running are stopped,
//     and trials that finished after one still running are dropped with them;
//   - a worker process dies (a crash, the OOM killer): its trial is started once more in a new
//     worker; if that one dies too, the batch stops with the worker's status in the message.
//     (Under MPI a rank whose item failed is not retried: the batch stops at once.)
// A worker dies with its parent (even by kill -9), so no orphan writes into the folder.
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/execution/trial_executor.hpp"
#include "wbtune/optim/trial_item.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/fault_injection.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace wbtune::parallel {
class MpiWorld;
}

namespace wbtune::optim {

// trial_NNNN under dir: the stem of a trial's CSV logs (.csv, _qpos.csv).
std::string trial_stem(const std::string& dir, int index);

// Runs trial `index` at omega with its CSV logs in dir, by `executor` (execution/). Throws
// Interrupted (its partial CSV logs removed) when a stop was requested during it.
scenario::TrialOutcome run_trial_logs(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                                      const std::string& dir, const scenario::FaultInjection& fault = {},
                                      const execution::TrialExecutor& executor = execution::in_process_executor());
// Scores trial `index` with `normaliser` (the first trial scored sets its scalings) into its record.
record::TrialRecord score_into_record(const scenario::TrialRunner& runner, int index, scenario::TrialOutcome& outcome,
                                      cost::CostNormaliser& normaliser);
// Both: one trial run and scored in this process.
record::TrialRecord run_trial(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                              const std::string& dir, cost::CostNormaliser& normaliser,
                              const scenario::FaultInjection& fault = {},
                              const execution::TrialExecutor& executor = execution::in_process_executor());

// Where a batch runs and what its workers need.
struct BatchSetup {
  const scenario::TrialRunner* runner = nullptr;
  std::string out_dir;
  // Test seam (scenario/fault_injection.hpp), called in the worker: local workers only.
  std::function<scenario::FaultInjection(int trial)> inject_fault;
  parallel::MpiWorld* mpi = nullptr;  // the ranks to use; local worker processes when null
  // Who runs the trials (local workers only: the ranks run wbtune's own rollouts).
  const execution::TrialExecutor* executor = &execution::in_process_executor();
};

// What a batch did. overhead_s: summed over the finished trials, the wall time each took from
// its worker's start to its record in this process, less the rollout itself (process start,
// transfer, reading the result).
struct BatchOutcome {
  int finished = 0;       // trials handed to on_finished (the batch's first ones)
  std::string stopped;    // empty when the whole batch finished; else why not
  bool interrupted = false;  // stopped by a stop request (else by a worker that died)
  double overhead_s = 0.0;
};

// Trials first_index, first_index + 1, ... at omegas, all at once; on_finished(k, outcome) for
// the k-th, in order. An exception from on_finished stops the other workers and propagates.
BatchOutcome run_batch(const BatchSetup& setup, int first_index, const std::vector<Eigen::VectorXd>& omegas,
                       const std::function<void(int k, scenario::TrialOutcome& outcome)>& on_finished);

// The worker's job: one trial item to its result (the outcome, with the text of the CSV logs
// when the item asks for them inline, written then in a scratch folder of the worker's own;
// or interrupted). inject_fault, when given, is asked for the trial's fault.
TrialItemResult run_trial_item(const scenario::TrialRunner& runner, const TrialItem& item,
                               const std::function<scenario::FaultInjection(int trial)>& inject_fault = {},
                               const execution::TrialExecutor& executor = execution::in_process_executor());
// The same on the texts that travel (trial_item.hpp), e.g. for the ranks of an MPI job other
// than 0, which serve items until rank 0 is done (MpiWorld::serve). Throws Error when `item`
// is unreadable.
std::string run_trial_item_text(const scenario::TrialRunner& runner, const std::string& item);

}  // namespace wbtune::optim
