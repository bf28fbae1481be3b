#pragma once
// One line of trials.jsonl: the record of one finished trial, the one type that the
// optimisation writes (optim/task_optimization), --resume reads back, the report reads
// (report/results_reader) and the benchmark keeps per run (evaluation/benchmark_run).
//
// It lives in its own module, record/, below optim/, evaluation/ and report/: report/ depends
// only on wbtune_common, mujoco and nlohmann-json and must not depend on optim/ (which brings
// the scenario, the simulator and the controller), so the record cannot live in optim/.
// Building a record from a trial's outcome is optim's (optim/trial_score.hpp), since only optim
// knows scenario::TrialOutcome; this module knows JSON only.
//
// The JSON form (keys sorted, as nlohmann::json writes them; a number that is not finite, NaN
// or infinity, is written as null, JSON having neither):
//   trial, omega, omega_names, cost {tracking, goal, energy, j_T, j_T_normalised, objective},
//   success, goal_error_m, closest_goal_error_m, goal_m, fell, failure, degraded_control_steps,
//   sim_s, rollout_wall_s, bo_update_s, confidence, predicted_failure_probability and
//   safety_bound_met (trials chosen with a failure classifier only), replay, batch (--parallel
//   runs only), context {NAME: value} (scenarios that declare one only),
//   cost_scalings {first_trial_max_energy, first_trial_total}
// Reading is strict: a missing required field or a value of the wrong type is an Error naming
// the field, and, through read_trial_log, the file and the line. The only fields a log may
// lack are those older logs lack; their fallbacks are here and nowhere else (from_json).
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::record {

// nullopt where the trial's value was not a finite number (written as null).
struct TrialCost {
  std::optional<double> tracking, goal, energy, j_T, j_T_normalised;
  double objective = 0.0;  // what the optimiser saw: normalised j_T, raised for failed trials
};

// The first trial's scalings of the cost normaliser (nullopt before there are any).
struct CostScalings {
  std::optional<double> first_trial_max_energy, first_trial_total;
};

struct TrialRecord {
  int trial = 0;  // 0 .. 1000000
  std::vector<double> omega;
  std::vector<std::string> omega_names;  // the scenario's names of the omega entries
  TrialCost cost;
  bool success = false;
  std::optional<double> goal_error_m;
  // Of the scored task; nullopt for a trial that ended before its first control step, and in
  // logs written before it was logged (absent there).
  std::optional<double> closest_goal_error_m;
  // The task's goal in world coordinates; nullopt in logs written before it was logged.
  std::optional<std::array<double, 3>> goal_m;
  bool fell = false;
  std::optional<std::string> failure;  // why the trial failed; nullopt when it did not
  int degraded_control_steps = 0;
  double sim_s = 0.0, rollout_wall_s = 0.0, bo_update_s = 0.0;
  std::optional<double> confidence;  // BO's, percent
  // What the optimiser's failure classifier predicted for this trial (bo/safe_search.hpp), and
  // whether the prediction met the user's bound (false: no candidate did; the least risky one
  // ran). nullopt (absent) without a classifier, for the nominal trial, and in older logs.
  std::optional<double> predicted_failure_probability;
  std::optional<bool> safety_bound_met;
  bool replay = false;               // the replay of the optimiser's recommendation
  // With --parallel N > 1: the batch the trial ran in (0 the nominal trial, alone; trials of
  // one batch ran at the same time). nullopt (absent from the JSON) when trials ran one by one.
  std::optional<int> batch;
  CostScalings cost_scalings;
  // The scenario's context values (scenario/scenario_context.hpp) by name: the disturbance
  // instance the trial ran in. Empty (absent from the JSON) when the scenario declares none.
  std::map<std::string, double> context;
};

nlohmann::json to_json(const TrialRecord& record);
// `where` names the source for messages, e.g. "/r/trials.jsonl:4"; throws Error naming it and
// the field.
TrialRecord from_json(const nlohmann::json& j, const std::string& where);

// trials.jsonl read back: the records in file order and their lines as read (a resumed run
// writes them back unchanged).
struct TrialLogFile {
  std::vector<TrialRecord> records;
  std::vector<std::string> lines;
  std::vector<int> line_numbers;   // of each record in the file (blank lines are skipped)
  std::optional<std::string> dropped;  // a warning when a half-written last line was dropped
};

// Reads FILE (trials.jsonl). A last line that does not parse (the run was killed while writing
// it) is dropped with a warning; any other bad line throws Error "FILE:LINE: ...". A file that
// is not a regular file is refused without opening it (a named pipe would block); a missing
// file is an Error too (callers that allow it check first).
TrialLogFile read_trial_log(const std::filesystem::path& file);

}  // namespace wbtune::record
