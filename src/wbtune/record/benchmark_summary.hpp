#pragma once
// summary.json of the sample-efficiency benchmark (evaluation/sample_efficiency.hpp): what was
// run, which instances were dropped and why, and the statistics of every optimiser
// (evaluation/run_statistics.hpp computes them); the type run_sample_efficiency builds, writes
// and returns, and `wbtune bench sample-efficiency` prints.
//
// The JSON form (keys sorted; a quantile beyond the budget and the success rate of an
// optimiser without runs are null):
//   family, scenario_file, seed, instance_range ("tuning" or "held_out"), budget, full_budget,
//   batch, jobs, check_levels, failure_cost, bo_overrides (the JSON object merged into BO's
//   settings, null: none), checks_reused_from (null: none), instances_generated,
//   instances_valid, instances_dropped [{instance, reason, parameters}], optimizers [names],
//   results {NAME: {runs, errors, successes, success_rate, median_trials_to_success,
//   q25_trials_to_success, q75_trials_to_success, median_trials_to_success_among_successes,
//   success_rate_after_trials, median_best_cost_after_trials, wall_s_total,
//   wall_s_median_per_run, optimisation_trials_run, success_rate_interval_95 {low, high},
//   average_running_time, average_running_time_interval_95 {low, high},
//   median_trials_to_success_interval_95 {low, high}, bootstrap {resamples, seed},
//   failed_trials {before_first_success, over_run: {falls, qp_failures, other_failures:
//   {total, mean_per_run}}}, success_rate_after_trials_interval_95 {low [k = 0..budget],
//   high [...]} (empty arrays without runs)}}, rules {NAME: text}, files {instances, runs, csv,
//   markdown, figure (success_rate.png), runtime_ecdf_figure (runtime_ecdf.png),
//   failed_trials_figure (failed_trials.png); the figures are null when they could not be
//   drawn}, figure_error (only then), wall_s, comparisons [{a, b, pairs, art_ratio (null unless
//   finite), art_ratio_kind ("finite", "infinite": only b succeeded, "undefined": neither did),
//   art_ratio_interval_95 {low, high}, undefined_resamples, a_fewer_trials, b_fewer_trials,
//   ties, sign_test_p, bootstrap {resamples, seed}}] (every pair of optimisers, in their order),
//   repeats, reflect.
// Reading is strict: a missing field or a value of the wrong type is an Error naming the file
// and the dotted field; results must hold exactly the optimisers named.
#include "wbtune/record/failed_trials.hpp"
#include "wbtune/record/instance_parameters.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::record {

// A 95 % interval. A bound that is nullopt is +infinity (the resamples without a success) or,
// for an optimiser without runs, unknown; null in JSON.
struct ConfidenceInterval {
  std::optional<double> low, high;
};

// Sample-efficiency statistics of one optimiser over the benchmark's valid instances.
struct OptimizerStatistics {
  std::string optimizer;
  int runs = 0;           // instances it ran on without an error
  int errors = 0;         // runs that could not be carried out (excluded from the rest)
  int successes = 0;
  double success_rate = 0.0;
  std::optional<double> median_trials_to_success;  // nullopt: more than the budget
  std::optional<double> q25_trials_to_success, q75_trials_to_success;
  std::optional<double> median_trials_among_successes;
  std::vector<double> success_rate_after;     // k = 0..budget: fraction of runs with a success within k trials
  std::vector<double> median_best_cost_after; // k = 0..budget: median over runs of the lowest objective in trials 0..k
  double wall_s_total = 0.0;                  // sum over its runs (runs in parallel overlap)
  double wall_s_median = 0.0;                 // per run
  double trials_total = 0.0;                  // optimisation trials run (nominal ones excluded)
  ConfidenceInterval success_rate_interval;   // Wilson score
  std::optional<double> average_running_time;  // aRT; nullopt: no success (+infinity) or no runs
  ConfidenceInterval average_running_time_interval;      // percentile bootstrap over runs
  ConfidenceInterval median_trials_to_success_interval;  // the same resamples
  int bootstrap_resamples = 0;
  std::uint64_t bootstrap_seed = 0;
  FailedTrialCounts failed_before_first_success;  // totals over its runs; JSON adds the mean per run
  FailedTrialCounts failed_over_run;
  // k = 0..budget: the 95 % percentile bootstrap band of success_rate_after (the same resamples
  // as the aRT interval); empty without runs.
  std::vector<double> success_rate_after_low, success_rate_after_high;
};

// results.NAME of summary.json (the name is the key, not in the object).
nlohmann::json to_json(const OptimizerStatistics& s);
OptimizerStatistics optimizer_statistics_from_json(const nlohmann::json& j, const std::string& optimizer,
                                                   const std::string& where, const std::string& path);

// A paired comparison of two optimisers on the runs both made (evaluation/optimizer_comparison.hpp).
struct OptimizerComparison {
  std::string a, b;
  int pairs = 0;
  std::string art_ratio_kind = "undefined";  // "finite", "infinite" (only b succeeded), "undefined" (neither did)
  std::optional<double> art_ratio;           // aRT(a) / aRT(b) when finite
  ConfidenceInterval art_ratio_interval;     // paired percentile bootstrap; a bound nullopt: +infinity
  int undefined_resamples = 0;               // resamples in which neither succeeded (left out)
  int a_fewer = 0, b_fewer = 0, ties = 0;    // pairs by trials to success
  double sign_test_p = 1.0;
  int bootstrap_resamples = 0;
  std::uint64_t bootstrap_seed = 0;
};

// An instance the instance check dropped.
struct DroppedInstance {
  int instance = 0;
  std::string reason;
  InstanceParameters parameters;
};

struct BenchmarkSummary {
  std::string family;
  std::string scenario_file;
  std::uint64_t seed = 0;
  bool held_out = false;  // instance_range "held_out" (else "tuning")
  int budget = 0;
  bool full_budget = false;
  int batch = 1;
  int jobs = 1;
  int check_levels = 0;   // 0: the family's witnesses instead of a grid
  double failure_cost = 0.0;
  std::string bo_overrides;        // JSON text of an object (compact when read back); empty: none
  std::string checks_reused_from;  // an earlier instances.jsonl; empty: none
  int instances_generated = 0;
  int instances_valid = 0;
  std::vector<DroppedInstance> instances_dropped;
  std::vector<std::string> optimizers;
  std::vector<OptimizerStatistics> results;  // one per optimizers entry, in that order
  std::map<std::string, std::string> rules;  // the rules of the benchmark, in words
  std::string figure_error;  // empty: the figures (success_rate.png, runtime_ecdf.png, failed_trials.png) were drawn
  double wall_s = 0.0;
  std::vector<OptimizerComparison> comparisons;  // every pair of optimisers, in their order
  int repeats = 1;       // runs per instance and optimiser (--repeats)
  bool reflect = false;  // each run saw a reflected box (--reflect)
};

// Throws Error when bo_overrides is not JSON text or results do not match optimizers.
nlohmann::json to_json(const BenchmarkSummary& summary);
BenchmarkSummary benchmark_summary_from_json(const nlohmann::json& j, const std::string& where);

// Writes FILE (write_json_file: replaced at once).
void write_benchmark_summary(const std::filesystem::path& file, const BenchmarkSummary& summary);
// FILE read strictly (read_json_file, then as benchmark_summary_from_json).
BenchmarkSummary read_benchmark_summary(const std::filesystem::path& file);

}  // namespace wbtune::record
