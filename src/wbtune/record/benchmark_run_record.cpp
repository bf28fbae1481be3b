#include "wbtune/record/benchmark_run_record.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

namespace wbtune::record {

namespace {

// reflected_axes: variable indices, each a whole number >= 0, ascending.
std::vector<int> axes_from(const JsonFields& f, const std::string& run_where) {
  std::vector<int> axes;
  for (double v : f.numbers("reflected_axes")) {
    if (!(v >= 0.0 && v < 1e9) || v != static_cast<double>(static_cast<int>(v)) || (!axes.empty() && v <= axes.back()))
      throw Error(run_where + ": field 'reflected_axes' must hold ascending whole numbers >= 0, got " + f.json().at("reflected_axes").dump());
    axes.push_back(static_cast<int>(v));
  }
  return axes;
}

}  // namespace

nlohmann::json to_json(const BenchmarkRun& run) {
  nlohmann::json trials = nlohmann::json::array();
  for (const TrialRecord& t : run.trials) trials.push_back(to_json(t));
  nlohmann::json j = {{"instance", run.instance},
                      {"optimizer", run.optimizer},
                      {"seed", run.seed},
                      {"budget", run.budget},
                      {"trials_to_success", run.trials_to_success ? nlohmann::json(*run.trials_to_success) : nlohmann::json(nullptr)},
                      {"success", run.trials_to_success.has_value()},
                      {"end_reason", run.end_reason},
                      {"wall_s", run.wall_s},
                      {"rollout_wall_s", run.rollout_wall_s},
                      {"trials", trials}};
  if (!run.error.empty()) j["error"] = run.error;
  if (run.repeat) j["repeat"] = *run.repeat;
  if (run.reflected_axes) j["reflected_axes"] = *run.reflected_axes;
  return j;
}

BenchmarkRun benchmark_run_from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  BenchmarkRun run;
  run.instance = f.integer("instance");
  run.optimizer = f.string("optimizer");
  const std::string run_where = where + ": run of " + run.optimizer + " on instance " + std::to_string(run.instance);
  run.seed = f.unsigned_integer("seed");
  run.budget = f.integer("budget");
  if (!f.contains("trials_to_success")) throw Error(where + ": missing field 'trials_to_success'");
  run.trials_to_success = f.optional_integer("trials_to_success");
  if (f.boolean("success") != run.trials_to_success.has_value())
    throw Error(run_where + ": field 'success' disagrees with field 'trials_to_success'");
  run.end_reason = f.string("end_reason");
  run.wall_s = f.number("wall_s");
  run.rollout_wall_s = f.number("rollout_wall_s");
  if (!f.has("trials") || !j.at("trials").is_array()) throw Error(where + ": field 'trials' must be an array of trial records");
  const nlohmann::json& trials = j.at("trials");
  for (std::size_t k = 0; k < trials.size(); ++k)
    run.trials.push_back(from_json(trials[k], run_where + ", trials[" + std::to_string(k) + "]"));
  run.error = f.optional_string("error").value_or("");
  run.repeat = f.optional_integer("repeat");
  if (run.repeat && *run.repeat < 0) throw Error(run_where + ": field 'repeat' must be >= 0, got " + std::to_string(*run.repeat));
  if (f.has("reflected_axes")) run.reflected_axes = axes_from(f, run_where);
  return run;
}

std::string to_text(const BenchmarkRun& run) { return to_json(run).dump(); }

BenchmarkRun benchmark_run_from_text(const std::string& text, const std::string& where) {
  return benchmark_run_from_json(parse_json_text(text, where), where);
}

}  // namespace wbtune::record
