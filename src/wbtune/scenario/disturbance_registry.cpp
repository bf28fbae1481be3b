#include "wbtune/scenario/disturbance_registry.hpp"

namespace wbtune::scenario {

// Each defined in its own file of disturbances/.
DisturbanceType obstacle_disturbance_type();
DisturbanceType payload_disturbance_type();
DisturbanceType push_disturbance_type();
DisturbanceType model_error_disturbance_type();
DisturbanceType actuator_disturbance_type();

const std::vector<DisturbanceType>& disturbance_types() {
  static const std::vector<DisturbanceType> types{obstacle_disturbance_type(), payload_disturbance_type(),
                                                  push_disturbance_type(), model_error_disturbance_type(),
                                                  actuator_disturbance_type()};
  return types;
}

std::vector<std::string> disturbance_type_names() {
  std::vector<std::string> names;
  for (const DisturbanceType& t : disturbance_types()) names.push_back(t.name);
  return names;
}

std::unique_ptr<DisturbanceSpec> read_disturbance(const io::YamlMap& map, const Scenario& scenario) {
  const std::string type = map.choice("type", disturbance_type_names());
  std::unique_ptr<DisturbanceSpec> spec;
  for (const DisturbanceType& t : disturbance_types())
    if (t.name == type) spec = t.read(map, scenario);
  spec->where = map.where();
  map.reject_unknown_keys();
  return spec;
}

}  // namespace wbtune::scenario
