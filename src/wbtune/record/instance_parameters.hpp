#pragma once
// What a problem instance of the sample-efficiency benchmark drew (evaluation/problem_family):
// each parameter by name, with its unit in the name ("plate_height_m", "mass_scale"), a number
// or a list of numbers (a point, "target_m"). Kept in name order, the order of the JSON object
// nlohmann::json writes, so two sets are equal exactly when their JSON forms are.
// The JSON form: one object, NAME: number or NAME: [numbers]; written in instances.jsonl, in
// summary.json's instances_dropped, in the sweep's work items and in an instance check's key.
// Reading is strict: an Error names the source, the field and what it holds.
#include "wbtune/record/json_fields.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <variant>
#include <vector>

namespace wbtune::record {

using ParameterValue = std::variant<double, std::vector<double>>;

struct InstanceParameters {
  std::map<std::string, ParameterValue> values;  // by name

  // The number named `name`; throws Error naming it when it is absent or a list.
  double number(const std::string& name) const;
  // The list named `name`; throws Error naming it when it is absent or a number.
  const std::vector<double>& numbers(const std::string& name) const;

  bool operator==(const InstanceParameters&) const = default;
};

nlohmann::json to_json(const InstanceParameters& parameters);
// Field `key` of `fields`: an object of numbers and arrays of numbers (finite).
InstanceParameters instance_parameters_from(const JsonFields& fields, std::string_view key);
// The compact JSON text, for messages and progress lines ({"plate_height_m":0.1,...}).
std::string parameters_text(const InstanceParameters& parameters);

}  // namespace wbtune::record
