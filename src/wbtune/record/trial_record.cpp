#include "wbtune/record/trial_record.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

#include <fstream>

namespace wbtune::record {

namespace {

nlohmann::json nullable(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }

nlohmann::json cost_json(const TrialCost& c) {
  return {{"tracking", nullable(c.tracking)}, {"goal", nullable(c.goal)},
          {"energy", nullable(c.energy)},     {"j_T", nullable(c.j_T)},
          {"j_T_normalised", nullable(c.j_T_normalised)}, {"objective", c.objective}};
}

TrialCost cost_from(const JsonFields& c) {
  TrialCost cost;
  cost.tracking = c.nullable_number("tracking");
  cost.goal = c.nullable_number("goal");
  cost.energy = c.nullable_number("energy");
  cost.j_T = c.nullable_number("j_T");
  cost.j_T_normalised = c.nullable_number("j_T_normalised");
  cost.objective = c.number("objective");
  return cost;
}

std::optional<std::array<double, 3>> point_from(const JsonFields& f, const char* key) {
  if (!f.has(key)) return std::nullopt;
  const std::vector<double> p = f.numbers(key);
  if (p.size() != 3)
    throw Error(f.where() + ": field '" + f.field_name(key) + "' has " + std::to_string(p.size()) + " entries, expected 3 (x, y, z)");
  return std::array<double, 3>{p[0], p[1], p[2]};
}

// Checked before it is converted: a number out of int's range would be undefined behaviour.
int trial_index(const JsonFields& f) {
  if (!f.has("trial")) throw Error(f.where() + ": missing field 'trial'");
  const nlohmann::json& index = f.json().at("trial");
  if (!index.is_number_integer() || index.get<long long>() < 0 || index.get<long long>() > 1000000)
    throw Error(f.where() + ": field 'trial' is " + index.dump() + ", expected a whole number in [0, 1000000]");
  return index.get<int>();
}

// The blank-line-free lines of FILE with their 1-based numbers.
std::vector<std::pair<int, std::string>> read_lines(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw Error(file.string() + ": cannot read it: not found");
  if (!std::filesystem::is_regular_file(status))
    throw Error(file.string() + ": is not a regular file (a named pipe or a device would block the read); it is not opened");
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot be read");
  std::vector<std::pair<int, std::string>> lines;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.emplace_back(number, line);
  return lines;
}

}  // namespace

nlohmann::json to_json(const TrialRecord& r) {
  nlohmann::json j;
  j["trial"] = r.trial;
  j["omega"] = r.omega;
  j["omega_names"] = r.omega_names;
  j["cost"] = cost_json(r.cost);
  j["success"] = r.success;
  j["goal_error_m"] = nullable(r.goal_error_m);
  j["closest_goal_error_m"] = nullable(r.closest_goal_error_m);
  j["goal_m"] = r.goal_m ? nlohmann::json(*r.goal_m) : nlohmann::json(nullptr);
  j["fell"] = r.fell;
  j["failure"] = r.failure ? nlohmann::json(*r.failure) : nlohmann::json(nullptr);
  j["degraded_control_steps"] = r.degraded_control_steps;
  j["sim_s"] = r.sim_s;
  j["rollout_wall_s"] = r.rollout_wall_s;
  j["bo_update_s"] = r.bo_update_s;
  j["confidence"] = nullable(r.confidence);
  // Only trials chosen with a failure classifier have them (the format is otherwise unchanged).
  if (r.predicted_failure_probability) j["predicted_failure_probability"] = nullable(r.predicted_failure_probability);
  if (r.safety_bound_met) j["safety_bound_met"] = *r.safety_bound_met;
  j["replay"] = r.replay;
  if (r.batch) j["batch"] = *r.batch;
  if (!r.context.empty()) j["context"] = r.context;
  j["cost_scalings"] = {{"first_trial_max_energy", nullable(r.cost_scalings.first_trial_max_energy)},
                        {"first_trial_total", nullable(r.cost_scalings.first_trial_total)}};
  return j;
}

TrialRecord from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  TrialRecord r;
  r.trial = trial_index(f);
  r.omega = f.numbers("omega");
  r.omega_names = f.strings("omega_names");
  r.cost = cost_from(f.object("cost"));
  r.success = f.boolean("success");
  r.goal_error_m = f.nullable_number("goal_error_m");
  // Fallbacks of older logs: closest_goal_error_m and goal_m were logged later; absent, they
  // read as unknown (nullopt), like a null.
  r.closest_goal_error_m = f.optional_number("closest_goal_error_m");
  r.goal_m = point_from(f, "goal_m");
  r.fell = f.boolean("fell");
  if (!f.contains("failure")) throw Error(where + ": missing field 'failure'");
  r.failure = f.optional_string("failure");
  r.degraded_control_steps = f.integer("degraded_control_steps");
  r.sim_s = f.number("sim_s");
  r.rollout_wall_s = f.number("rollout_wall_s");
  r.bo_update_s = f.number("bo_update_s");
  r.confidence = f.nullable_number("confidence");
  // Logged since the failure classifier; absent in older logs (unknown, like null).
  r.predicted_failure_probability = f.optional_number("predicted_failure_probability");
  r.safety_bound_met = f.optional_boolean("safety_bound_met");
  r.replay = f.boolean("replay");
  // Only trials of a run with --parallel N > 1 have it.
  r.batch = f.optional_integer("batch");
  if (r.batch && *r.batch < 0) throw Error(where + ": field 'batch' is " + std::to_string(*r.batch) + ", expected a whole number >= 0");
  // Only scenarios that declare a context have it.
  if (const std::optional<JsonFields> context = f.optional_object("context"))
    for (const auto& item : context->json().items()) r.context.emplace(item.key(), context->number(item.key()));
  const JsonFields scalings = f.object("cost_scalings");
  r.cost_scalings.first_trial_max_energy = scalings.nullable_number("first_trial_max_energy");
  r.cost_scalings.first_trial_total = scalings.nullable_number("first_trial_total");
  return r;
}

TrialLogFile read_trial_log(const std::filesystem::path& file) {
  const std::vector<std::pair<int, std::string>> lines = read_lines(file);
  TrialLogFile log;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& [number, text] = lines[i];
    const std::string where = file.string() + ":" + std::to_string(number);
    nlohmann::json json;
    try {
      json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      if (i + 1 == lines.size()) {  // a run killed while writing leaves a half line at the end
        log.dropped = where + ": the last line, line " + std::to_string(number) +
                      ", does not parse (half-written when the run stopped?) and was skipped";
        break;
      }
      throw Error(where + ": malformed JSON: " + e.what());
    }
    log.records.push_back(from_json(json, where));
    log.lines.push_back(text);
    log.line_numbers.push_back(number);
  }
  return log;
}

}  // namespace wbtune::record
