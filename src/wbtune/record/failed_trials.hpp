#pragma once
// Failed trials by kind, counted the same way for one run (summary.json's failed_trials, the
// report, optimize's last line) and for a benchmark's runs (evaluation/run_statistics.hpp,
// benchmark_summary.hpp): what a user of a real robot pays for before the task succeeds.
//   a fall        the trial fell (record `fell`);
//   a QP failure  its failure text names one ("qp_failure:", the controller had to soften its QP);
//   other         any other failure text (MuJoCo warning, divergence, a controller exception);
//   none          no failure text: an unsuccessful trial that ran to its time limit did not fail.
// Only optimisation trials count: trial 0, the nominal one, is the problem, not the optimiser's.
#include "wbtune/record/trial_record.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace wbtune::record {

enum class TrialFailure { None, Fall, QpFailure, Other };
TrialFailure trial_failure(const TrialRecord& trial);

struct FailedTrialCounts {
  int falls = 0;
  int qp_failures = 0;
  int other_failures = 0;
  bool operator==(const FailedTrialCounts&) const = default;
};

struct RunFailedTrials {
  FailedTrialCounts before_first_success;  // trials 1..trials_to_success - 1 (a run without a success: all)
  FailedTrialCounts over_run;              // trials 1.. of the run (a batch may go on after its success)
  bool operator==(const RunFailedTrials&) const = default;
};

// trials: the run's records (by their trial index).
RunFailedTrials count_failed_trials(const std::vector<TrialRecord>& trials, std::optional<int> trials_to_success);

// {before_first_success: {falls, qp_failures, other_failures}, over_run: {...}}; reading is
// strict (`where` names the source and `path` the field for messages).
nlohmann::json to_json(const RunFailedTrials& counts);
RunFailedTrials run_failed_trials_from_json(const nlohmann::json& j, const std::string& where, const std::string& path);

}  // namespace wbtune::record
