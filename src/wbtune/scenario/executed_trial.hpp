#pragma once
// A trial that another program ran (a real robot, another simulator, a user's own loop), as its
// log gives it back, and its scoring against the trial's reference (trial_reference.hpp).
// The log is CSV (columns: common/trial_log_columns.hpp, looked up by name): "# trial_id: ID"
// on a comment line before the header, then one row per control step with the trial clock t,
// the scored task's point act_x..z, the goal task's goal_act_x..z when that is another task,
// a tau_ column for every actuated joint, and optionally fell, stopped (the program ended the
// trial itself: an emergency stop, a safety limit) and degraded (its controller left its
// nominal mode), each 0 or 1; other columns (err_<task>, contact forces) are kept, not scored.
// Reading is strict, so that nothing half-read enters the optimiser: a missing or repeated
// column, a row with another number of fields, a value that is not a finite number, a flag
// other than 0 or 1, no rows, a first time that is not the trial's start, times that do not
// increase or run past the time limit, the trial id of another trial, and a log that ends
// before the trial did (no goal, fall, stop or time limit reached) are each a LogRefused naming
// the file, the line, the column and the value.
// Scoring is TrialScoring's (trial_scoring.hpp) on the same numbers as wbtune's own rollout: the
// reference at each logged t from the trajectory, the rows up to the first that reaches the goal,
// falls or stops (later rows are ignored, as wbtune's own rollout would not have run them).
#include "wbtune/common/error.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/trial_outcome.hpp"
#include "wbtune/scenario/trial_reference.hpp"

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace wbtune::scenario {

// A log that cannot be taken: the trial may be run again; nothing of it was used.
class LogRefused : public Error {
 public:
  using Error::Error;
};

struct ExecutedStep {
  double t = 0.0;
  Eigen::Vector3d actual = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_actual = Eigen::Vector3d::Zero();
  Eigen::VectorXd tau;
  bool fell = false, stopped = false, degraded = false;
};

struct ExecutedTrial {
  std::string trial_id;
  std::vector<ExecutedStep> steps;
  std::vector<std::string> task_error_columns;  // err_<task> columns, as given
  Eigen::MatrixXd task_errors;                  // one row per step
};

// `text` is the log's content, `where` its name in messages (a file, "the body of a request").
ExecutedTrial parse_executed_trial(std::string_view text, const std::string& where, const TrialReference& reference,
                                   const std::string& trial_id);
ExecutedTrial read_executed_trial(const std::string& path, const TrialReference& reference, const std::string& trial_id);

// The outcome, as TrialRunner::run would give it for the same steps (wall_time left 0: the
// caller's). Throws LogRefused, naming `where`, for a log that ends before the trial did.
TrialOutcome score_executed_trial(const Scenario& s, const TrialReference& reference, const ExecutedTrial& log,
                                  const std::string& where);

}  // namespace wbtune::scenario
