#pragma once
// Algorithm 1 on one results folder (the paper's lines 1-13): the nominal trial; if it failed,
// the optimiser's suggestions, one at a time or in batches (--parallel), until it stops, the
// budget is spent or a stop is requested; then its recommendation, replayed unless that omega
// already ran. Every trial is either read back from the log of a resumed run (checked against
// what the optimiser proposes now) or run, logged to trials.jsonl and reported as it ends.
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/optimizers/optimizer.hpp"
#include "wbtune/record/run_summary.hpp"
#include "wbtune/record/trial_record.hpp"

#include <vector>

namespace wbtune::optim {

// Runs the loop and fills `summary`'s fields about the trials (outcomes, counts, timings, the
// optimisation's end); returns every trial kept, in order (the replay of the recommendation
// last, if it ran). `finished` holds the trials of a resumed run (empty otherwise).
std::vector<record::TrialRecord> run_trial_loop(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options,
                                                optimizers::Optimizer& optimizer, const record::TrialLogFile& finished,
                                                int max_trials, record::RunSummary& summary);

}  // namespace wbtune::optim
