#pragma once
// One benchmark run of the sample-efficiency benchmark (evaluation/benchmark_run.hpp: one
// optimiser on one problem instance) and its runs.jsonl line: the type a worker returns for a
// run item (as text, to_text), the benchmark writes one line of per run and the statistics
// (evaluation/run_statistics.hpp) read.
//
// The JSON form (keys sorted): instance, optimizer, seed, budget, trials_to_success (null:
// none succeeded), success (whether one did), end_reason, wall_s, rollout_wall_s, trials (each
// a trials.jsonl record, trial_record.hpp), error (only for a run that could not be carried out),
// repeat (0..R-1, only in a sweep with --repeats R > 1), reflected_axes (the variables whose
// axis the optimiser saw flipped, ascending; only with --reflect, then possibly empty).
// Reading is strict: a missing field or a value of the wrong type is an Error naming the source,
// the run, the trial and the field; success must agree with trials_to_success.
#include "wbtune/record/trial_record.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::record {

struct BenchmarkRun {
  int instance = 0;
  std::string optimizer;
  std::uint64_t seed = 0;
  int budget = 0;
  std::vector<TrialRecord> trials;  // trial 0 (nominal) first, as trials.jsonl records
  std::optional<int> trials_to_success;
  std::string end_reason;
  double wall_s = 0.0;
  double rollout_wall_s = 0.0;
  std::string error;  // set when the run could not be carried out (then the rest is partial)
  std::optional<int> repeat;                       // set in a sweep with more than one repeat
  std::optional<std::vector<int>> reflected_axes;  // set with --reflect; trials keep the original omega
};

nlohmann::json to_json(const BenchmarkRun& run);
// `where` names the source for messages (e.g. "/o/runs.jsonl line 2"); throws Error naming it,
// the run and the field.
BenchmarkRun benchmark_run_from_json(const nlohmann::json& j, const std::string& where);
// The run as one line of compact JSON text (a runs.jsonl line, a run item's result), and back.
std::string to_text(const BenchmarkRun& run);
BenchmarkRun benchmark_run_from_text(const std::string& text, const std::string& where);

}  // namespace wbtune::record
