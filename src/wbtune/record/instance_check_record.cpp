#include "wbtune/record/instance_check_record.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

#include <vector>

namespace wbtune::record {

namespace {

// A key that must be present, its value possibly null.
void require_key(const JsonFields& f, std::string_view key) {
  if (!f.contains(key)) throw Error(f.where() + ": missing field '" + f.field_name(key) + "'");
}

InstanceCheck check_from(const JsonFields& f) {
  InstanceCheck c;
  c.instance = f.integer("instance");
  c.valid = f.boolean("valid");
  c.reason = f.string("reason");
  c.nominal_success = f.boolean("nominal_success");
  c.nominal_goal_error = f.number("nominal_goal_error_m");
  require_key(f, "nominal_failure");
  c.nominal_failure = f.optional_string("nominal_failure").value_or("");
  c.grid_points = f.integer("grid_points");
  c.trials = f.integer("trials");
  require_key(f, "success_omega");
  if (f.has("success_omega")) {
    const std::vector<double> omega = f.numbers("success_omega");
    c.success_omega = Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size()));
  }
  c.wall_s = f.number("wall_s");
  return c;
}

}  // namespace

nlohmann::json to_json(const InstanceCheck& c) {
  const nlohmann::json omega = c.success_omega ? nlohmann::json(std::vector<double>(c.success_omega->data(), c.success_omega->data() + c.success_omega->size()))
                                               : nlohmann::json(nullptr);
  return {{"instance", c.instance},
          {"valid", c.valid},
          {"reason", c.reason},
          {"nominal_success", c.nominal_success},
          {"nominal_goal_error_m", c.nominal_goal_error},
          {"nominal_failure", c.nominal_failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.nominal_failure)},
          {"grid_points", c.grid_points},
          {"trials", c.trials},
          {"success_omega", omega},
          {"wall_s", c.wall_s}};
}

InstanceCheck instance_check_from_json(const nlohmann::json& j, const std::string& where) {
  return check_from(JsonFields(j, where));
}

std::string to_text(const InstanceCheck& check) { return to_json(check).dump(); }

InstanceCheck instance_check_from_text(const std::string& text, const std::string& where) {
  return instance_check_from_json(parse_json_text(text, where), where);
}

std::string to_text(const CheckKey& key) {
  return nlohmann::json{{"scenario_file", key.scenario_file},
                        {"fnv1a", key.fnv1a},
                        {"parameters", to_json(key.parameters)},
                        {"levels", key.levels}}
      .dump();
}

CheckKey check_key_from_text(const std::string& text, const std::string& where) {
  const nlohmann::json j = parse_json_text(text, where);
  const JsonFields f(j, where);
  return {f.string("scenario_file"), f.string("fnv1a"), instance_parameters_from(f, "parameters"), f.integer("levels")};
}

nlohmann::json to_json(const InstanceLine& line) {
  nlohmann::json j = to_json(line.check);
  j["parameters"] = to_json(line.parameters);
  if (line.check_key) j["check_key"] = to_text(*line.check_key);
  return j;
}

InstanceLine instance_line_from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  InstanceLine line;
  line.check = check_from(f);
  line.parameters = instance_parameters_from(f, "parameters");
  if (const std::optional<std::string> key = f.optional_string("check_key"))
    line.check_key = check_key_from_text(*key, where + ": field 'check_key'");
  return line;
}

std::string to_text(const InstanceLine& line) { return to_json(line).dump(); }

InstanceLine instance_line_from_text(const std::string& text, const std::string& where) {
  return instance_line_from_json(parse_json_text(text, where), where);
}

}  // namespace wbtune::record
