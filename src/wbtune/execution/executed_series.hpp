#pragma once
// What is kept of a trial that a program outside wbtune ran, in the form of wbtune's own trial
// log (STEM.csv: t, ref_*, act_*, goal_err, tau_*, err_*; common/trial_log_columns.hpp), so the
// report, the movie and the Python module read it as they read wbtune's rollouts. Its rows are
// the scored ones (up to the step that ended the trial); ref_* is the reference wbtune gave,
// goal_err recomputed as scoring computes it; err_* are the program's, when it gave them.
#include "wbtune/scenario/executed_trial.hpp"
#include "wbtune/scenario/trial_outcome.hpp"
#include "wbtune/scenario/trial_reference.hpp"

#include <string>

namespace wbtune::execution {

// `rows`: how many of the log's steps were scored (the outcome's sums.steps).
std::string executed_series_csv(const scenario::TrialReference& reference, const scenario::ExecutedTrial& log, int rows);
// The header alone: the log of a trial that gave no log back (timed out).
std::string empty_series_csv(const scenario::TrialReference& reference);

}  // namespace wbtune::execution
