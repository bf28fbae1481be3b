#pragma once
// The texts that carry one trial of a batch (optim/trial_batch.hpp) to a worker and its result
// back, through the process pool or an MPI rank (parallel/, which moves them unread):
//   TrialItem        which trial, at which omega, where its CSV logs go;
//   TrialItemResult  its outcome (scenario::TrialOutcome, bit for bit), with the text of its CSV
//                    logs when the item asked for them inline (a rank, whose file system may be
//                    another host's), or that a stop was requested during it.
// Their text is JSON (keys sorted):
//   item    {"dir": FOLDER, "inline_logs": BOOL, "omega": [NUMBER...], "trial": INDEX}
//   result  {"outcome": OUTCOME} + {"csv": TEXT, "qpos_csv": TEXT} when inline, or {"interrupted": true}
//   OUTCOME {"omega": [X...], "sums": [steps, duration, tracking, goal, energy, tracking_dt,
//            goal_dt, energy_dt, max_energy, min_goal_error_sq], "success", "goal_error",
//            "goal": [X, X, X], "fell", "failure", "sim_time", "wall_time", "degraded_steps"}
// where an X is a JSON number (written so that it reads back bit for bit) or, JSON having no
// NaN or infinity, the text "nan", "inf" or "-inf". The omega of an item is finite.
// It lives in optim/, not record/, because it holds scenario::TrialOutcome (record/ is below
// scenario/).
// Reading is strict: text that is not JSON, a missing or mistyped field, a field not listed
// above, or a result with both or neither of outcome and interrupted, is an Error naming
// `where` and the field.
#include "wbtune/scenario/trial_outcome.hpp"

#include <optional>
#include <string>
#include <vector>

namespace wbtune::optim {

struct TrialItem {
  int trial = 0;              // the trial's index (its CSV logs are trial_NNNN*.csv)
  std::vector<double> omega;  // finite
  std::string dir;            // where a local worker writes the CSV logs
  bool inline_logs = false;   // the logs come back in the result instead (an MPI rank)
};

// The text of the two CSV logs of a trial (.csv, _qpos.csv).
struct InlineLogs {
  std::string csv, qpos_csv;
};

struct TrialItemResult {
  bool interrupted = false;           // a stop was requested during the trial: no outcome
  scenario::TrialOutcome outcome;     // when not interrupted
  std::optional<InlineLogs> logs;     // when the item asked for them inline (and not interrupted)
};

std::string to_text(const TrialItem& item);
TrialItem trial_item_from_text(const std::string& text, const std::string& where);

std::string to_text(const TrialItemResult& result);
TrialItemResult trial_item_result_from_text(const std::string& text, const std::string& where);

}  // namespace wbtune::optim
