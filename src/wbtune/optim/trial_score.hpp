#pragma once
// What an optimiser sees of a trial: the normalised task-quality cost j_T / J_1 (paper eq. 12,
// J_1 from the first trial scored, the nominal one), raised to at least the scenario's failure
// cost for a trial that ended abnormally (fall, instability, QP failure). A non-finite cost
// makes the trial a failure scored at the failure cost, so an optimiser never sees NaN; so
// does a trial that ended at its first control step (no duration to average over: 'too_short').
// `wbtune optimize` and the sample-efficiency benchmark both score with it, and both keep a
// scored trial as its trials.jsonl record (record/trial_record.hpp), built by make_trial_record.
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <string>
#include <vector>

namespace wbtune::optim {

struct TrialScore {
  cost::TrialCost cost;
  double objective = 0.0;
};

// May mark `outcome` failed (non-finite cost).
TrialScore score_trial(scenario::TrialOutcome& outcome, cost::CostNormaliser& normaliser, double failure_cost);

// The record of trial `index` scored `score`; a number that is not finite becomes nullopt (JSON
// null). bo_update_s, confidence and replay are left at their defaults: they are the caller's.
record::TrialRecord make_trial_record(int index, const scenario::TrialOutcome& outcome, const TrialScore& score,
                                      const std::vector<std::string>& omega_names);

}  // namespace wbtune::optim
