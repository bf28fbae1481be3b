#pragma once
// The disturbance types a scenario can use, registered in one list (disturbance_registry.cpp).
// A type reads its own keys of a `disturbances` entry; the scenario read so far (tasks, control
// period, termination) is there to check references and durations against. Adding a type: its
// files in disturbances/ and one line in the list.
#include "wbtune/scenario/disturbance.hpp"
#include "wbtune/io/yaml_map.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::scenario {

struct DisturbanceType {
  std::string name;     // the value of `type:` in a disturbances entry
  std::string summary;  // one line for documentation and messages
  std::function<std::unique_ptr<DisturbanceSpec>(const io::YamlMap& map, const Scenario& scenario)> read;
};

const std::vector<DisturbanceType>& disturbance_types();
std::vector<std::string> disturbance_type_names();

// One `disturbances` entry: its type, then the type's keys; rejects keys nobody read.
std::unique_ptr<DisturbanceSpec> read_disturbance(const io::YamlMap& map, const Scenario& scenario);

// Rethrows an Error from `f` with the disturbance's `where` in front.
template <class F>
auto at_disturbance(const DisturbanceSpec& d, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    throw Error(d.where + e.what());
  }
}

}  // namespace wbtune::scenario
