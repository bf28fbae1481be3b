#pragma once
// summary.json: the outcome of one `wbtune optimize` or `wbtune rollout` run, the one type that
// optim/task_optimization builds, writes and returns (optimize_task, rollout_task), --resume
// reads back (optim/run_resume), the report and the movie read (report/results_reader), the
// CLI and `wbtune bench parallel` print, and the Python module returns as a dict (its JSON
// form, so the dict's keys are the file's).
//
// The JSON form (keys sorted, as nlohmann::json writes them; a number that is not finite is
// written as null, JSON having neither NaN nor infinity):
//   scenario, scenario_file, scene_model, robot_model, robot_description (only when the
//   scenario has one), omega_names, omega_units, bounds {lower, upper}, snapshot_times,
//   camera {lookat, distance, azimuth, elevation: each only when the scenario gives it},
//   preset, optimizer, trials_run_by (only for trials run outside wbtune: "command",
//   "function", "http"), context {NAME: value} (scenarios that declare one only), experience
//   {store, trials_learned_from} (runs with --experience only), goal (null: unknown), nominal, optimized {trial, success, goal_error_m,
//   omega, cost, fell}, trials, trials_to_success (null: none succeeded), failed_trials
//   {before_first_success, over_run: {falls, qp_failures, other_failures}} (failed_trials.hpp;
//   absent in summaries written before it), confidence (null), converged, sim_s, rollout_wall_s, rollout_realtime_factor, wall_s;
//   an optimisation's only (a rollout writes none of them): seed, recommended (null when the
//   run was interrupted), stop_reason, interrupted, resumed_trials, cost_scalings
//   {first_trial_max_energy, first_trial_total}, parallel {width, workers, batches,
//   trials_in_workers, worker_overhead_s, worker_overhead_fraction} (--parallel N > 1 only);
//   already_finished: true only in what optimize_task returns for a run that had finished when
//   it was asked to resume it (never in the file).
// Reading is strict: a missing required field or a value of the wrong type is an Error naming
// the file and the dotted field. The fields older summaries lack have their fallbacks in
// from_json and nowhere else.
#include "wbtune/record/camera_settings.hpp"
#include "wbtune/record/failed_trials.hpp"
#include "wbtune/record/trial_record.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::record {

// summary.json's nominal, optimized and recommended: one trial of the run.
struct TrialOutcome {
  int trial = 0;
  bool success = false;
  std::optional<double> goal_error_m;  // nullopt when it was not a finite number (null)
  std::vector<double> omega;           // as long as omega_names
  double cost = 0.0;                   // the objective the optimiser saw
  bool fell = false;
};

// The outcome entry of trials.jsonl record `t`.
TrialOutcome outcome_of(const TrialRecord& t);

nlohmann::json to_json(const CameraSettings& camera);
// `where` names the source, `path` the field ("camera") for messages.
CameraSettings camera_from_json(const nlohmann::json& j, const std::string& where, const std::string& path = "camera");

// How a run with --parallel N > 1 ran its trials.
struct ParallelRun {
  int width = 1;                  // trials at a time
  std::string workers;            // "processes" or "mpi_ranks"
  int batches = 0;                // after the nominal trial's
  int trials_in_workers = 0;      // trials run in worker processes or on ranks
  double worker_overhead_s = 0.0; // the workers' time beyond their rollouts
  double worker_overhead_fraction = 0.0;  // that, per rollout second
};

// What only an optimisation records (a rollout has none of it).
struct OptimizationEnd {
  std::uint64_t seed = 0;
  // The optimiser's own recommendation (Algorithm 1 line 13), which may be another trial than
  // the best observed; nullopt when the run was interrupted or the nominal trial succeeded.
  std::optional<TrialOutcome> recommended;
  std::string stop_reason;
  bool interrupted = false;
  int resumed_trials = 0;       // read back from trials.jsonl by --resume
  CostScalings cost_scalings;   // the first trial's (nullopt before there are any)
  std::optional<ParallelRun> parallel;  // nullopt for a run of one trial at a time
};

struct RunSummary {
  // What was run: the scenario and its files (absolute paths, or relative to the results folder).
  std::string scenario, scenario_file, scene_model;
  std::string robot_model;        // the controller's robot model
  std::string robot_description;  // empty: the scenario names none (absent from the JSON)
  std::vector<std::string> omega_names;
  std::vector<std::string> omega_units;  // as long as omega_names ("" for none)
  std::vector<double> lower, upper;      // the bounds, as long as omega_names
  std::vector<double> snapshot_times;    // empty: the report picks its own
  CameraSettings camera;
  // preset: a BO run's preset ("paper", "default"), "" for every other optimiser and for a
  // rollout; optimizer: the optimiser's own name ("bo-paper", "random", ...; "rollout").
  std::string preset, optimizer;
  std::string trials_run_by;  // empty: wbtune's own rollouts (execution/trial_executor.hpp route())
  std::map<std::string, double> context;  // the instance (scenario/scenario_context.hpp); empty: none declared
  // The experience store the run learned from and added to, and how many of its trials it
  // learned from (0: a cold start); none without --experience.
  struct Experience {
    std::string store;
    int trials_learned_from = 0;
  };
  std::optional<Experience> experience;
  std::optional<std::array<double, 3>> goal;  // the task's goal, world coordinates

  TrialOutcome nominal;
  TrialOutcome optimized;  // the best trial observed: a success first, then the lowest cost
  int trials = 0;          // run, the replay of the recommendation not counted
  std::optional<int> trials_to_success;
  // Of the trials after the nominal one; nullopt only in summaries written before it was.
  std::optional<RunFailedTrials> failed_trials;
  std::optional<double> confidence;  // the optimiser's, percent
  bool converged = false;
  double sim_s = 0.0, rollout_wall_s = 0.0, rollout_realtime_factor = 0.0, wall_s = 0.0;
  std::optional<OptimizationEnd> optimisation;  // nullopt: a rollout
  bool already_finished = false;  // see the header comment

  // Whether the run's optimiser keeps a surrogate (BO: a run with a preset), so that
  // optimize writes surrogate.json when the nominal trial failed and omega has two or more
  // components.
  bool surrogate_expected() const;
};

nlohmann::json to_json(const RunSummary& summary);
// `where` names the source for messages (the file); throws Error naming it and the field.
RunSummary run_summary_from_json(const nlohmann::json& j, const std::string& where);

// FILE (summary.json) read strictly; Error when it is missing, not a regular file, larger than a
// summary can be (16 MB), malformed, or any field is wrong.
RunSummary read_run_summary(const std::filesystem::path& file);
// Writes FILE (write_json_file: replaced at once).
void write_run_summary(const std::filesystem::path& file, const RunSummary& summary);

}  // namespace wbtune::record
