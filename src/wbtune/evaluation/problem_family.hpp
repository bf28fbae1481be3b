#pragma once
// Families of problem instances for the sample-efficiency benchmark, generated from a seed by
// editing a loaded scenario (never its YAML text):
//   obstacle  scenarios/obstacle_avoidance.yaml with the plate's height above the hand's start
//             (its offset z) in [0.08, 0.16] m and the time it appears in [0.8, 1.2] s;
//   weight    scenarios/heavy_weight.yaml with the payload (cube) mass in [0.8, 1.5] kg and the
//             target, the last waypoint of the optimised task, moved by up to 3 cm per axis.
// Instance k draws its parameters from its own stream (seed, k), so it is the same whatever
// the number of instances asked for.
#include "wbtune/scenario/scenario.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace wbtune::evaluation {

enum class Family { obstacle, weight };

// "obstacle" | "weight"; throws wbtune::Error naming the value otherwise.
Family family_from_name(const std::string& name);
std::string family_name(Family family);
// The shipped scenario file a family is built on (absolute).
std::string default_family_scenario(Family family);

struct FamilyRanges {
  double plate_height_min = 0.08, plate_height_max = 0.16;  // m above the hand's start
  double plate_time_min = 0.8, plate_time_max = 1.2;        // s
  double mass_min = 0.8, mass_max = 1.5;                    // kg
  double target_offset = 0.03;                              // m, per axis, either sign
};

struct ProblemInstance {
  int index = 0;
  Family family = Family::obstacle;
  nlohmann::json parameters;  // what was drawn, with units in the key names
  scenario::Scenario scenario;
};

// Throws wbtune::Error when the base scenario lacks what the family edits (one obstacle; a
// payload and a trajectory on the optimised task), naming the scenario file.
std::vector<ProblemInstance> generate_instances(Family family, const scenario::Scenario& base, std::uint64_t seed, int count,
                                                const FamilyRanges& ranges = {});

}  // namespace wbtune::evaluation
