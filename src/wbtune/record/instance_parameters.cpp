#include "wbtune/record/instance_parameters.hpp"

#include "wbtune/common/error.hpp"

namespace wbtune::record {

namespace {

const ParameterValue& value_named(const InstanceParameters& p, const std::string& name) {
  const auto found = p.values.find(name);
  if (found == p.values.end()) throw Error("instance parameters: no parameter '" + name + "' in " + parameters_text(p));
  return found->second;
}

}  // namespace

double InstanceParameters::number(const std::string& name) const {
  const ParameterValue& value = value_named(*this, name);
  if (!std::holds_alternative<double>(value))
    throw Error("instance parameters: '" + name + "' is a list of numbers, not a number");
  return std::get<double>(value);
}

const std::vector<double>& InstanceParameters::numbers(const std::string& name) const {
  const ParameterValue& value = value_named(*this, name);
  if (!std::holds_alternative<std::vector<double>>(value))
    throw Error("instance parameters: '" + name + "' is a number, not a list of numbers");
  return std::get<std::vector<double>>(value);
}

nlohmann::json to_json(const InstanceParameters& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& entry : p.values) std::visit([&](const auto& v) { j[entry.first] = v; }, entry.second);
  return j;
}

InstanceParameters instance_parameters_from(const JsonFields& fields, std::string_view key) {
  const JsonFields object = fields.object(key);
  InstanceParameters p;
  for (const auto& item : object.json().items()) {
    if (item.value().is_array())
      p.values.emplace(item.key(), object.numbers(item.key()));
    else
      p.values.emplace(item.key(), object.number(item.key()));
  }
  return p;
}

std::string parameters_text(const InstanceParameters& p) { return to_json(p).dump(); }

}  // namespace wbtune::record
