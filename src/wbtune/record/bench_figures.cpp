#include "wbtune/record/bench_figures.hpp"

#include "wbtune/common/error.hpp"

#include <nlohmann/json.hpp>

namespace wbtune::record {

namespace {

nlohmann::json value_json(const BenchFigures::Value& value) {
  return std::visit(
      [](const auto& v) -> nlohmann::json {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>) return nullptr;
        else return v;
      },
      value);
}

nlohmann::json figures_json(const BenchFigures& figures) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : figures.values()) j[name] = value_json(value);
  return j;
}

}  // namespace

std::string BenchFigures::json_line() const { return figures_json(*this).dump(); }

std::string BenchFigures::text() const {
  std::string out;
  for (const auto& [name, value] : values_) out += "  " + name + " = " + value_json(value).dump() + "\n";
  return out;
}

BenchFigures BenchFigures::from_json_line(const std::string& line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw Error("benchmark figures: the line is not JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object()) throw Error("benchmark figures: the line is not a JSON object: " + line.substr(0, 80));
  BenchFigures figures;
  for (const auto& [name, v] : j.items()) {
    if (v.is_null()) figures.values_[name] = std::monostate{};
    else if (v.is_boolean()) figures.set(name, v.get<bool>());
    else if (v.is_number_integer()) figures.set(name, v.get<std::int64_t>());
    else if (v.is_number()) figures.set(name, v.get<double>());
    else if (v.is_string()) figures.set(name, v.get<std::string>());
    else throw Error("benchmark figures: figure '" + name + "' is not a number, flag, text or null: " + v.dump());
  }
  return figures;
}

}  // namespace wbtune::record
