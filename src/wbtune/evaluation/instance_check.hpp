#pragma once
// Keeps a problem instance physically honest before it enters the benchmark:
//  1. its nominal trial (the default omega) must fail, else there is nothing to optimise;
//  2. some omega within the bounds must succeed, found by a fixed search that favours no
//     optimiser: the full grid of `levels` equally spaced values per variable (bounds
//     included), tried in lexicographic order, skipping the nominal point, until one succeeds;
//     or, for an instance that carries witnesses (problem_family.hpp), those omegas in order.
// An instance failing either test is dropped, with the reason.
#include "wbtune/evaluation/problem_family.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace wbtune::evaluation {

struct InstanceCheck {
  int instance = 0;
  bool valid = false;
  std::string reason;                     // why it was dropped, or how it passed
  bool nominal_success = false;
  double nominal_goal_error = 0.0;        // m
  std::string nominal_failure;            // empty, or why the nominal rollout ended abnormally
  int grid_points = 0;                    // levels^dimension, or the number of witnesses
  int trials = 0;                         // rollouts the check ran (the nominal one included)
  std::optional<Eigen::VectorXd> success_omega;  // the first grid point that succeeded
  double wall_s = 0.0;
};

// Grid levels per variable used by the check of a family: 5 for the 2-D obstacle problem
// (25 points), 3 for the 4-D weight problem (81 points).
int check_levels(Family family);

// Runs the check (simulations; tens of seconds to minutes).
InstanceCheck check_instance(const ProblemInstance& instance, int levels);

nlohmann::json to_json(const InstanceCheck& check);
InstanceCheck check_from_json(const nlohmann::json& j);

}  // namespace wbtune::evaluation
