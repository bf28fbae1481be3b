#include "wbtune/optim/trial_item.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string_view>

namespace wbtune::optim {

namespace {

using nlohmann::json;
using record::JsonFields;

json parse(const std::string& text, const std::string& where) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(where + ": not JSON (" + e.what() + ")");
  }
}

std::string shown(const json& j) {
  std::string text = j.dump();
  return text.size() > 80 ? text.substr(0, 77) + "..." : text;
}

void only_keys(const JsonFields& f, std::initializer_list<std::string_view> keys) {
  for (const auto& item : f.json().items())
    if (std::find(keys.begin(), keys.end(), item.key()) == keys.end())
      throw Error(f.where() + ": unknown field '" + f.field_name(item.key()) + "'");
}

// nlohmann writes doubles so that they read back bit for bit; JSON has no NaN or infinity, so
// those travel as text.
json number_json(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
}

double number_from(const json& j, const std::string& where, const std::string& field) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string& text = j.get_ref<const std::string&>();
    if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw Error(where + ": field '" + field + "' must be a number or \"nan\", \"inf\" or \"-inf\", got " + shown(j));
}

double number_field(const JsonFields& f, std::string_view key) {
  if (!f.contains(key)) throw Error(f.where() + ": missing field '" + f.field_name(key) + "'");
  return number_from(f.json().at(std::string(key)), f.where(), f.field_name(key));
}

// The array field `key`, of `size` elements when given.
const json& array_field(const JsonFields& f, std::string_view key, std::optional<std::size_t> size = std::nullopt) {
  const std::string name = f.field_name(key);
  if (!f.contains(key)) throw Error(f.where() + ": missing field '" + name + "'");
  const json& value = f.json().at(std::string(key));
  if (!value.is_array() || (size && value.size() != *size))
    throw Error(f.where() + ": field '" + name + "' must be an array" + (size ? " of " + std::to_string(*size) + " elements" : "") +
                ", got " + shown(value));
  return value;
}

double element(const JsonFields& f, const json& array, std::string_view key, std::size_t i) {
  return number_from(array[i], f.where(), f.field_name(key) + "[" + std::to_string(i) + "]");
}

json outcome_json(const scenario::TrialOutcome& o) {
  const cost::CostSums& c = o.sums;
  json omega = json::array(), goal = json::array();
  for (Eigen::Index i = 0; i < o.omega.size(); ++i) omega.push_back(number_json(o.omega(i)));
  for (int i = 0; i < 3; ++i) goal.push_back(number_json(o.goal(i)));
  return {{"omega", omega},
          {"sums", {c.steps, number_json(c.duration), number_json(c.tracking), number_json(c.goal), number_json(c.energy),
                    number_json(c.tracking_dt), number_json(c.goal_dt), number_json(c.energy_dt), number_json(c.max_energy),
                    number_json(c.min_goal_error_sq)}},
          {"success", o.success},
          {"goal_error", number_json(o.goal_error)},
          {"goal", goal},
          {"fell", o.fell},
          {"failure", o.failure},
          {"sim_time", number_json(o.sim_time)},
          {"wall_time", number_json(o.wall_time)},
          {"degraded_steps", o.degraded_steps}};
}

cost::CostSums sums_from(const JsonFields& f) {
  const json& s = array_field(f, "sums", 10);
  if (!s[0].is_number_integer() || s[0].get<long long>() < 0 || s[0].get<long long>() > std::numeric_limits<int>::max())
    throw Error(f.where() + ": field '" + f.field_name("sums") + "[0]' (steps) must be a whole number >= 0, got " + shown(s[0]));
  const auto x = [&](std::size_t i) { return element(f, s, "sums", i); };
  return {s[0].get<int>(), x(1), x(2), x(3), x(4), x(5), x(6), x(7), x(8), x(9)};
}

scenario::TrialOutcome outcome_from(const JsonFields& f) {
  only_keys(f, {"degraded_steps", "failure", "fell", "goal", "goal_error", "omega", "sim_time", "success", "sums", "wall_time"});
  scenario::TrialOutcome o;
  const json& omega = array_field(f, "omega");
  o.omega.resize(static_cast<Eigen::Index>(omega.size()));
  for (std::size_t i = 0; i < omega.size(); ++i) o.omega(static_cast<Eigen::Index>(i)) = element(f, omega, "omega", i);
  o.sums = sums_from(f);
  o.success = f.boolean("success");
  o.goal_error = number_field(f, "goal_error");
  const json& goal = array_field(f, "goal", 3);
  for (std::size_t i = 0; i < 3; ++i) o.goal(static_cast<Eigen::Index>(i)) = element(f, goal, "goal", i);
  o.fell = f.boolean("fell");
  o.failure = f.string("failure");
  o.sim_time = number_field(f, "sim_time");
  o.wall_time = number_field(f, "wall_time");
  o.degraded_steps = f.integer("degraded_steps");
  return o;
}

}  // namespace

std::string to_text(const TrialItem& item) {
  return json{{"trial", item.trial}, {"omega", item.omega}, {"dir", item.dir}, {"inline_logs", item.inline_logs}}.dump();
}

TrialItem trial_item_from_text(const std::string& text, const std::string& where) {
  const json j = parse(text, where);
  const JsonFields f(j, where);
  only_keys(f, {"dir", "inline_logs", "omega", "trial"});
  TrialItem item;
  item.trial = f.integer("trial");
  item.omega = f.numbers("omega");
  item.dir = f.string("dir");
  item.inline_logs = f.boolean("inline_logs");
  return item;
}

std::string to_text(const TrialItemResult& result) {
  if (result.interrupted) return json{{"interrupted", true}}.dump();
  json j = {{"outcome", outcome_json(result.outcome)}};
  if (result.logs) {
    j["csv"] = result.logs->csv;
    j["qpos_csv"] = result.logs->qpos_csv;
  }
  return j.dump();
}

TrialItemResult trial_item_result_from_text(const std::string& text, const std::string& where) {
  const json j = parse(text, where);
  const JsonFields f(j, where);
  TrialItemResult result;
  if (f.contains("interrupted")) {
    if (f.contains("outcome")) throw Error(where + ": holds both 'outcome' and 'interrupted'");
    only_keys(f, {"interrupted"});
    if (!f.boolean("interrupted"))
      throw Error(where + ": field 'interrupted' must be true (a trial that was not interrupted has an outcome)");
    result.interrupted = true;
    return result;
  }
  only_keys(f, {"csv", "outcome", "qpos_csv"});
  result.outcome = outcome_from(f.object("outcome"));
  if (f.contains("csv") || f.contains("qpos_csv")) result.logs = InlineLogs{f.string("csv"), f.string("qpos_csv")};
  return result;
}

}  // namespace wbtune::optim
