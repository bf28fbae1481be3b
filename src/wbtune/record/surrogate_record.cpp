#include "wbtune/record/surrogate_record.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

#include <algorithm>
#include <cmath>

namespace wbtune::record {

namespace {

std::array<int, 2> dims_from(const JsonFields& f) {
  const std::vector<double> dims = f.numbers("dims");
  if (dims.size() != 2) throw Error(f.where() + ": field 'dims' must have 2 entries, got " + std::to_string(dims.size()));
  std::array<int, 2> out{};
  for (std::size_t k = 0; k < 2; ++k) {
    if (!(dims[k] >= 0.0 && dims[k] <= 1000.0) || dims[k] != std::floor(dims[k]))
      throw Error(f.where() + ": field 'dims' must hold omega indices (integers >= 0), got " + f.json().at("dims").dump());
    out[k] = static_cast<int>(dims[k]);
  }
  return out;
}

// The grid: x, y and the len(y) x len(x) mean and std.
void read_grid(const JsonFields& f, SurrogateRecord& g) {
  g.x = f.numbers("x");
  g.y = f.numbers("y");
  if (g.x.size() < 2 || g.y.size() < 2)
    throw Error(f.where() + ": fields 'x' and 'y' need at least 2 grid values each, got " + std::to_string(g.x.size()) +
                " and " + std::to_string(g.y.size()));
  const auto on_grid = [&](const char* key) {
    std::vector<std::vector<double>> m = f.matrix(key);
    if (m.size() != g.y.size() || m.front().size() != g.x.size())
      throw Error(f.where() + ": field '" + key + "' is " + std::to_string(m.size()) + " x " + std::to_string(m.front().size()) +
                  ", expected len(y) x len(x) = " + std::to_string(g.y.size()) + " x " + std::to_string(g.x.size()));
    return m;
  };
  g.mean = on_grid("mean");
  g.std = on_grid("std");
}

// The observed samples with their costs, and the optimum; each omega must have the
// components `dims` names.
void read_samples(const JsonFields& f, SurrogateRecord& g) {
  if (!f.has("samples") || !f.json().at("samples").is_array())
    throw Error(f.where() + ": field 'samples' must be an array of omega arrays");
  if (!f.json().at("samples").empty()) g.samples = f.matrix("samples");
  g.costs = f.numbers("costs");
  if (g.costs.size() != g.samples.size())
    throw Error(f.where() + ": field 'costs' has " + std::to_string(g.costs.size()) + " entries but 'samples' has " +
                std::to_string(g.samples.size()));
  g.optimum = f.numbers("optimum");
  const auto max_dim = static_cast<std::size_t>(std::max(g.dims[0], g.dims[1]));
  const auto check_dim = [&](const std::vector<double>& omega, const std::string& what) {
    if (omega.size() <= max_dim)
      throw Error(f.where() + ": " + what + " has " + std::to_string(omega.size()) +
                  " components, but 'dims' refers to component " + std::to_string(max_dim));
  };
  for (std::size_t i = 0; i < g.samples.size(); ++i) check_dim(g.samples[i], "samples[" + std::to_string(i) + "]");
  check_dim(g.optimum, "optimum");
}

// slice: null, or {fixed: {"k": value}} with omega indices k.
std::map<int, double> slice_from(const JsonFields& f) {
  if (!f.contains("slice")) throw Error(f.where() + ": missing field 'slice'");
  std::map<int, double> fixed_values;
  const std::optional<JsonFields> slice = f.optional_object("slice");
  if (!slice) return fixed_values;
  const JsonFields fixed = slice->object("fixed");
  for (const auto& [key, value] : fixed.json().items()) {
    int index = -1;
    try {
      std::size_t used = 0;
      index = std::stoi(key, &used);
      if (used != key.size()) index = -1;
    } catch (const std::exception&) {
    }
    if (index < 0) throw Error(f.where() + ": field 'slice.fixed' has key '" + key + "', expected an omega index");
    fixed_values[index] = fixed.number(key);
  }
  return fixed_values;
}

}  // namespace

nlohmann::json to_json(const SurrogateRecord& g) {
  nlohmann::json j;
  j["dims"] = g.dims;
  j["names"] = g.names;
  j["x"] = g.x;
  j["y"] = g.y;
  j["mean"] = g.mean;
  j["std"] = g.std;
  j["samples"] = g.samples;
  j["costs"] = g.costs;
  j["optimum"] = g.optimum;
  if (g.slice_fixed.empty()) {
    j["slice"] = nullptr;
  } else {
    nlohmann::json fixed = nlohmann::json::object();
    for (const auto& [index, value] : g.slice_fixed) fixed[std::to_string(index)] = value;
    j["slice"] = {{"fixed", fixed}};
  }
  return j;
}

SurrogateRecord surrogate_from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  SurrogateRecord g;
  g.dims = dims_from(f);
  const std::vector<std::string> names = f.strings("names");
  if (names.size() != 2) throw Error(where + ": field 'names' must have 2 entries, got " + std::to_string(names.size()));
  g.names = {names[0], names[1]};
  read_grid(f, g);
  read_samples(f, g);
  g.slice_fixed = slice_from(f);
  return g;
}

SurrogateRecord read_surrogate_record(const std::filesystem::path& file) {
  return surrogate_from_json(read_json_file(file), file.string());
}

void write_surrogate_record(const std::filesystem::path& file, const SurrogateRecord& surrogate) {
  write_json_file(file, to_json(surrogate));
}

}  // namespace wbtune::record
