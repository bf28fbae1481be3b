#pragma once
// Families of problem instances for the sample-efficiency benchmark, generated from a seed by
// editing a loaded scenario (never its YAML text):
//   obstacle  scenarios/obstacle_avoidance.yaml with the plate's height above the hand's start
//             (its offset z) in [0.08, 0.16] m and the time it appears in [0.8, 1.2] s;
//   obstacle_early  the same plate sooner and higher: [0.12, 0.16] m, [0.5, 0.7] s, a smaller
//             success region (on obstacle random search needs a median of 3 to 5 trials);
//   weight    scenarios/heavy_weight.yaml with the payload (cube) mass in [0.8, 1.5] kg and the
//             target, the last waypoint of the optimised task, moved by up to 3 cm per axis;
//   push      scenarios/push_reach.yaml with the push's force scaled to [3.5, 5] N (its
//             direction kept) and its start in [1.0, 2.0] s;
//   model_error  scenarios/model_error_reach.yaml with the bodies' mass (and inertia) scale in
//             [1.4, 1.7];
//   actuator  scenarios/weak_arm_reach.yaml with the motors' torque scale in [0.75, 0.85];
//   course    scenarios/obstacle_course.yaml (12 variables) with the low plate's height above
//             the hand's start in [0.07, 0.09] m and the high plate's in [0.22, 0.26] m. Its
//             instance check tries the family's hand-drawn weave (a witness) instead of a
//             grid, which would need 3^12 rollouts.
// Every family is one row of the table in problem_family.cpp: its name, its scenario, how many
// grid levels the instance check uses and how an instance is drawn.
// Instance k draws its parameters from its own stream (seed, k), so it is the same whatever
// the number of instances asked for.
#include "wbtune/record/instance_parameters.hpp"
#include "wbtune/scenario/scenario.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace wbtune::evaluation {

using record::InstanceParameters;

enum class Family { obstacle, obstacle_early, weight, push, model_error, actuator, course };

// A family by its name; throws wbtune::Error naming the value and the choices otherwise.
Family family_from_name(const std::string& name);
std::vector<std::string> family_names();
std::string family_name(Family family);
// The shipped scenario file a family is built on (absolute).
std::string default_family_scenario(Family family);

// Where the obstacle families put their one plate.
struct PlateRanges {
  double height_min, height_max;  // m above the hand's start
  double time_min, time_max;      // s, when it appears
};

struct FamilyRanges {
  PlateRanges plate{0.08, 0.16, 0.8, 1.2};
  // obstacle_early: the plate appears sooner and higher, so the hand must be up faster: at the
  // corners of these ranges 8-11 of the 81 points of a 9 x 9 grid over omega succeed (at the
  // obstacle family's, 14-28).
  PlateRanges early_plate{0.12, 0.16, 0.5, 0.7};
  double mass_min = 0.8, mass_max = 1.5;                    // kg
  double target_offset = 0.03;                              // m, per axis, either sign
  double push_force_min = 3.5, push_force_max = 5.0;        // N, magnitude
  double push_time_min = 1.0, push_time_max = 2.0;          // s
  double mass_scale_min = 1.4, mass_scale_max = 1.7;
  double torque_scale_min = 0.75, torque_scale_max = 0.85;
  double low_plate_height_min = 0.07, low_plate_height_max = 0.09;    // m above the hand's start
  double high_plate_height_min = 0.22, high_plate_height_max = 0.26;  // m above the hand's start
};

struct ProblemInstance {
  int index = 0;
  Family family = Family::obstacle;
  InstanceParameters parameters;  // what was drawn, with units in the names
  scenario::Scenario scenario;
  // Omegas (real units) drawn from the instance's geometry, not by any optimiser, that the
  // family expects to succeed; when there are any, the instance check tries these instead of
  // its grid (instance_check.hpp).
  std::vector<Eigen::VectorXd> witnesses;
};

// Grid levels per variable of the instance check (instance_check.hpp) for this family (0 for
// a family whose instances carry witnesses instead).
int family_check_levels(Family family);

// Throws wbtune::Error when the base scenario lacks what the family edits (one obstacle; a
// payload and a trajectory on the optimised task; a push; a model error; an actuator fault),
// naming the scenario file.
std::vector<ProblemInstance> generate_instances(Family family, const scenario::Scenario& base, std::uint64_t seed, int count,
                                                const FamilyRanges& ranges = {});

}  // namespace wbtune::evaluation
