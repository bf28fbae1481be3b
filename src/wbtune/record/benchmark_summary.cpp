#include "wbtune/record/benchmark_summary.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

namespace wbtune::record {

namespace {

nlohmann::json nullable(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }

void require_key(const JsonFields& f, std::string_view key) {
  if (!f.contains(key)) throw Error(f.where() + ": missing field '" + f.field_name(key) + "'");
}

std::optional<double> required_nullable(const JsonFields& f, std::string_view key) {
  require_key(f, key);
  return f.optional_number(key);
}

nlohmann::json interval_json(const ConfidenceInterval& i) { return {{"low", nullable(i.low)}, {"high", nullable(i.high)}}; }

ConfidenceInterval interval_from(const JsonFields& f, std::string_view key) {
  const JsonFields i = f.object(key);
  return {required_nullable(i, "low"), required_nullable(i, "high")};
}

nlohmann::json count_json(int total, int runs) {
  return {{"total", total}, {"mean_per_run", runs ? nlohmann::json(static_cast<double>(total) / runs) : nlohmann::json(nullptr)}};
}

nlohmann::json failed_json(const FailedTrialCounts& c, int runs) {
  return {{"falls", count_json(c.falls, runs)},
          {"qp_failures", count_json(c.qp_failures, runs)},
          {"other_failures", count_json(c.other_failures, runs)}};
}

// The totals; mean_per_run is derived from them, but must be there.
FailedTrialCounts failed_from(const JsonFields& f, std::string_view key) {
  const JsonFields c = f.object(key);
  const auto total = [&](std::string_view kind) {
    const JsonFields k = c.object(kind);
    require_key(k, "mean_per_run");
    (void)k.optional_number("mean_per_run");
    return k.integer("total");
  };
  return {total("falls"), total("qp_failures"), total("other_failures")};
}

nlohmann::json figure_json(const BenchmarkSummary& s, const char* file) {
  return s.figure_error.empty() ? nlohmann::json(file) : nlohmann::json(nullptr);
}

// The file names summary.json lists; the figures' are null when they could not be drawn.
nlohmann::json files_json(const BenchmarkSummary& s) {
  return {{"instances", "instances.jsonl"},
          {"runs", "runs.jsonl"},
          {"csv", "summary.csv"},
          {"markdown", "summary.md"},
          {"figure", figure_json(s, "success_rate.png")},
          {"runtime_ecdf_figure", figure_json(s, "runtime_ecdf.png")},
          {"failed_trials_figure", figure_json(s, "failed_trials.png")}};
}

nlohmann::json dropped_json(const std::vector<DroppedInstance>& dropped) {
  nlohmann::json j = nlohmann::json::array();
  for (const DroppedInstance& d : dropped)
    j.push_back({{"instance", d.instance}, {"reason", d.reason}, {"parameters", to_json(d.parameters)}});
  return j;
}

// The array of objects at `key` (which must be there), each read by read_one.
template <class Read>
auto objects_from(const JsonFields& f, const std::string& key, const Read& read_one) {
  require_key(f, key);
  const nlohmann::json& list = f.json().at(key);
  if (!list.is_array()) throw Error(f.where() + ": field '" + key + "' must be an array, got " + list.dump());
  std::vector<decltype(read_one(f))> out;
  for (std::size_t k = 0; k < list.size(); ++k) out.push_back(read_one(JsonFields(list[k], f.where(), key + "[" + std::to_string(k) + "]")));
  return out;
}

DroppedInstance dropped_from(const JsonFields& d) {
  return {d.integer("instance"), d.string("reason"), instance_parameters_from(d, "parameters")};
}

// The bootstrap a statistic was drawn with: {resamples, seed}.
nlohmann::json bootstrap_json(int resamples, std::uint64_t seed) { return {{"resamples", resamples}, {"seed", seed}}; }

void bootstrap_from(const JsonFields& f, int& resamples, std::uint64_t& seed) {
  const JsonFields bootstrap = f.object("bootstrap");
  resamples = bootstrap.integer("resamples");
  seed = bootstrap.unsigned_integer("seed");
}

nlohmann::json comparison_json(const OptimizerComparison& c) {
  return {{"a", c.a},
          {"b", c.b},
          {"pairs", c.pairs},
          {"art_ratio", nullable(c.art_ratio)},
          {"art_ratio_kind", c.art_ratio_kind},
          {"art_ratio_interval_95", interval_json(c.art_ratio_interval)},
          {"undefined_resamples", c.undefined_resamples},
          {"a_fewer_trials", c.a_fewer},
          {"b_fewer_trials", c.b_fewer},
          {"ties", c.ties},
          {"sign_test_p", c.sign_test_p},
          {"bootstrap", bootstrap_json(c.bootstrap_resamples, c.bootstrap_seed)}};
}

OptimizerComparison comparison_from(const JsonFields& f) {
  OptimizerComparison c;
  c.a = f.string("a");
  c.b = f.string("b");
  c.pairs = f.integer("pairs");
  c.art_ratio = required_nullable(f, "art_ratio");
  c.art_ratio_kind = f.string("art_ratio_kind");
  if (c.art_ratio_kind != "finite" && c.art_ratio_kind != "infinite" && c.art_ratio_kind != "undefined")
    throw Error(f.where() + ": field '" + f.field_name("art_ratio_kind") + "' must be \"finite\", \"infinite\" or \"undefined\", got \"" +
                c.art_ratio_kind + "\"");
  c.art_ratio_interval = interval_from(f, "art_ratio_interval_95");
  c.undefined_resamples = f.integer("undefined_resamples");
  c.a_fewer = f.integer("a_fewer_trials");
  c.b_fewer = f.integer("b_fewer_trials");
  c.ties = f.integer("ties");
  c.sign_test_p = f.number("sign_test_p");
  bootstrap_from(f, c.bootstrap_resamples, c.bootstrap_seed);
  return c;
}

nlohmann::json results_json(const BenchmarkSummary& s) {
  if (s.results.size() != s.optimizers.size())
    throw Error("benchmark summary: " + std::to_string(s.results.size()) + " results for " + std::to_string(s.optimizers.size()) +
                " optimisers");
  nlohmann::json results = nlohmann::json::object();
  for (std::size_t k = 0; k < s.results.size(); ++k) {
    if (s.results[k].optimizer != s.optimizers[k])
      throw Error("benchmark summary: result " + std::to_string(k) + " is of '" + s.results[k].optimizer + "', expected '" +
                  s.optimizers[k] + "'");
    results[s.optimizers[k]] = to_json(s.results[k]);
  }
  return results;
}

std::vector<OptimizerStatistics> results_from(const JsonFields& f, const std::vector<std::string>& optimizers) {
  const JsonFields results = f.object("results");
  if (results.json().size() != optimizers.size())
    throw Error(f.where() + ": field 'results' has " + std::to_string(results.json().size()) + " entries, expected one per "
                "optimizers entry (" + std::to_string(optimizers.size()) + ")");
  std::vector<OptimizerStatistics> stats;
  for (const std::string& name : optimizers)
    stats.push_back(optimizer_statistics_from_json(results.object(name).json(), name, f.where(), results.field_name(name)));
  return stats;
}

std::map<std::string, std::string> rules_from(const JsonFields& f) {
  const JsonFields rules = f.object("rules");
  std::map<std::string, std::string> out;
  for (const auto& item : rules.json().items()) out[item.key()] = rules.string(item.key());
  return out;
}

// bo_overrides: null, or the object merged into BO's settings.
std::string overrides_from(const JsonFields& f) {
  require_key(f, "bo_overrides");
  if (!f.has("bo_overrides")) return "";
  return f.object("bo_overrides").json().dump();
}

// files.figure and the other figures are null exactly when figure_error says why.
std::string figure_error_from(const JsonFields& f) {
  const JsonFields files = f.object("files");
  for (const char* key : {"instances", "runs", "csv", "markdown"}) (void)files.string(key);
  const std::string error = f.optional_string("figure_error").value_or("");
  for (const char* key : {"figure", "runtime_ecdf_figure", "failed_trials_figure"}) {
    require_key(files, key);
    if (files.has(key) == !error.empty())
      throw Error(f.where() + ": field '" + files.field_name(key) + "' must be null exactly when field 'figure_error' is given");
    if (error.empty()) (void)files.string(key);
  }
  return error;
}

// The band: low and high of one length, success_rate_after's or (no runs) none.
void band_from(const JsonFields& f, OptimizerStatistics& s) {
  const JsonFields band = f.object("success_rate_after_trials_interval_95");
  s.success_rate_after_low = band.numbers("low");
  s.success_rate_after_high = band.numbers("high");
  const std::size_t n = s.success_rate_after_low.size();
  if (s.success_rate_after_high.size() != n || (n != 0 && n != s.success_rate_after.size()))
    throw Error(f.where() + ": field '" + band.field_name("low") + "' and '" + band.field_name("high") + "' have " +
                std::to_string(n) + " and " + std::to_string(s.success_rate_after_high.size()) +
                " values, expected none or one per success_rate_after_trials entry (" +
                std::to_string(s.success_rate_after.size()) + ")");
}

}  // namespace

nlohmann::json to_json(const OptimizerStatistics& s) {
  return {{"runs", s.runs},
          {"errors", s.errors},
          {"successes", s.successes},
          {"success_rate", s.runs ? nlohmann::json(s.success_rate) : nlohmann::json(nullptr)},  // no runs: no rate
          {"median_trials_to_success", nullable(s.median_trials_to_success)},
          {"q25_trials_to_success", nullable(s.q25_trials_to_success)},
          {"q75_trials_to_success", nullable(s.q75_trials_to_success)},
          {"median_trials_to_success_among_successes", nullable(s.median_trials_among_successes)},
          {"success_rate_after_trials", s.success_rate_after},
          {"median_best_cost_after_trials", s.median_best_cost_after},
          {"wall_s_total", s.wall_s_total},
          {"wall_s_median_per_run", s.wall_s_median},
          {"optimisation_trials_run", s.trials_total},
          {"success_rate_interval_95", interval_json(s.success_rate_interval)},
          {"average_running_time", nullable(s.average_running_time)},
          {"average_running_time_interval_95", interval_json(s.average_running_time_interval)},
          {"median_trials_to_success_interval_95", interval_json(s.median_trials_to_success_interval)},
          {"bootstrap", bootstrap_json(s.bootstrap_resamples, s.bootstrap_seed)},
          {"failed_trials",
           {{"before_first_success", failed_json(s.failed_before_first_success, s.runs)},
            {"over_run", failed_json(s.failed_over_run, s.runs)}}},
          {"success_rate_after_trials_interval_95", {{"low", s.success_rate_after_low}, {"high", s.success_rate_after_high}}}};
}

OptimizerStatistics optimizer_statistics_from_json(const nlohmann::json& j, const std::string& optimizer,
                                                   const std::string& where, const std::string& path) {
  const JsonFields f(j, where, path);
  OptimizerStatistics s;
  s.optimizer = optimizer;
  s.runs = f.integer("runs");
  s.errors = f.integer("errors");
  s.successes = f.integer("successes");
  const std::optional<double> rate = required_nullable(f, "success_rate");
  if (rate.has_value() != (s.runs > 0))
    throw Error(where + ": field '" + f.field_name("success_rate") + "' must be null exactly when runs is 0");
  s.success_rate = rate.value_or(0.0);
  s.median_trials_to_success = required_nullable(f, "median_trials_to_success");
  s.q25_trials_to_success = required_nullable(f, "q25_trials_to_success");
  s.q75_trials_to_success = required_nullable(f, "q75_trials_to_success");
  s.median_trials_among_successes = required_nullable(f, "median_trials_to_success_among_successes");
  s.success_rate_after = f.numbers("success_rate_after_trials");
  s.median_best_cost_after = f.numbers("median_best_cost_after_trials");
  s.wall_s_total = f.number("wall_s_total");
  s.wall_s_median = f.number("wall_s_median_per_run");
  s.trials_total = f.number("optimisation_trials_run");
  s.success_rate_interval = interval_from(f, "success_rate_interval_95");
  s.average_running_time = required_nullable(f, "average_running_time");
  s.average_running_time_interval = interval_from(f, "average_running_time_interval_95");
  s.median_trials_to_success_interval = interval_from(f, "median_trials_to_success_interval_95");
  bootstrap_from(f, s.bootstrap_resamples, s.bootstrap_seed);
  const JsonFields failed = f.object("failed_trials");
  s.failed_before_first_success = failed_from(failed, "before_first_success");
  s.failed_over_run = failed_from(failed, "over_run");
  band_from(f, s);
  return s;
}

nlohmann::json to_json(const BenchmarkSummary& s) {
  nlohmann::json j;
  j["family"] = s.family;
  j["scenario_file"] = s.scenario_file;
  j["seed"] = s.seed;
  j["instance_range"] = s.held_out ? "held_out" : "tuning";
  j["budget"] = s.budget;
  j["full_budget"] = s.full_budget;
  j["batch"] = s.batch;
  j["jobs"] = s.jobs;
  j["check_levels"] = s.check_levels;
  j["failure_cost"] = s.failure_cost;
  j["bo_overrides"] = s.bo_overrides.empty() ? nlohmann::json(nullptr) : parse_json_text(s.bo_overrides, "bo_overrides");
  j["checks_reused_from"] = s.checks_reused_from.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.checks_reused_from);
  j["instances_generated"] = s.instances_generated;
  j["instances_valid"] = s.instances_valid;
  j["instances_dropped"] = dropped_json(s.instances_dropped);
  j["optimizers"] = s.optimizers;
  j["results"] = results_json(s);
  j["rules"] = s.rules;
  j["files"] = files_json(s);
  if (!s.figure_error.empty()) j["figure_error"] = s.figure_error;
  j["wall_s"] = s.wall_s;
  j["repeats"] = s.repeats;
  j["reflect"] = s.reflect;
  j["comparisons"] = nlohmann::json::array();
  for (const OptimizerComparison& c : s.comparisons) j["comparisons"].push_back(comparison_json(c));
  return j;
}

BenchmarkSummary benchmark_summary_from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  BenchmarkSummary s;
  s.family = f.string("family");
  s.scenario_file = f.string("scenario_file");
  s.seed = f.unsigned_integer("seed");
  const std::string range = f.string("instance_range");
  if (range != "tuning" && range != "held_out")
    throw Error(where + ": field 'instance_range' must be \"tuning\" or \"held_out\", got \"" + range + "\"");
  s.held_out = range == "held_out";
  s.budget = f.integer("budget");
  s.full_budget = f.boolean("full_budget");
  s.batch = f.integer("batch");
  s.jobs = f.integer("jobs");
  s.check_levels = f.integer("check_levels");
  s.failure_cost = f.number("failure_cost");
  s.bo_overrides = overrides_from(f);
  require_key(f, "checks_reused_from");
  s.checks_reused_from = f.optional_string("checks_reused_from").value_or("");
  s.instances_generated = f.integer("instances_generated");
  s.instances_valid = f.integer("instances_valid");
  s.instances_dropped = objects_from(f, "instances_dropped", dropped_from);
  s.optimizers = f.strings("optimizers");
  s.results = results_from(f, s.optimizers);
  s.rules = rules_from(f);
  s.figure_error = figure_error_from(f);
  s.wall_s = f.number("wall_s");
  s.comparisons = objects_from(f, "comparisons", comparison_from);
  s.repeats = f.integer("repeats");
  s.reflect = f.boolean("reflect");
  return s;
}

void write_benchmark_summary(const std::filesystem::path& file, const BenchmarkSummary& summary) {
  write_json_file(file, to_json(summary));
}

BenchmarkSummary read_benchmark_summary(const std::filesystem::path& file) {
  return benchmark_summary_from_json(read_json_file(file), file.string());
}

}  // namespace wbtune::record
