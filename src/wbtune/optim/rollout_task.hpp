#pragma once
// `wbtune rollout`: one trial of a scenario at a given omega (the nominal one when none is
// given), in a results folder of its own, logged and summarised like an optimisation trial
// (trials.jsonl with one record, the trial's CSV logs, summary.json with optimizer "rollout"
// and no optimisation block).
#include "wbtune/record/run_summary.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <optional>
#include <string>

namespace wbtune::optim {

// Returns the summary (also written as summary.json). Throws Error for a dangerous or
// non-empty --out (unless `overwrite`) and an unwritable file; a failing trial is a result.
record::RunSummary rollout_task(const scenario::TrialRunner& runner, const std::optional<Eigen::VectorXd>& omega,
                                const std::string& out_dir, std::ostream* progress, bool overwrite = false);

}  // namespace wbtune::optim
