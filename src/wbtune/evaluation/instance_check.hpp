#pragma once
// Keeps a problem instance physically honest before it enters the benchmark:
//  1. its nominal trial (the default omega) must fail, else there is nothing to optimise;
//  2. some omega within the bounds must succeed, found by a fixed search that favours no
//     optimiser: the full grid of `levels` equally spaced values per variable (bounds
//     included), tried in lexicographic order, skipping the nominal point, until one succeeds;
//     or, for an instance that carries witnesses (problem_family.hpp), those omegas in order.
// An instance failing either test is dropped, with the reason.
#include "wbtune/evaluation/problem_family.hpp"
#include "wbtune/record/instance_check_record.hpp"

namespace wbtune::evaluation {

// The check's outcome; its JSON form and instances.jsonl line are record/instance_check_record.hpp's.
using record::InstanceCheck;

// Grid levels per variable used by the check of a family: 5 for the 2-D obstacle problem
// (25 points), 3 for the 4-D weight problem (81 points).
int check_levels(Family family);

// Runs the check (simulations; tens of seconds to minutes).
InstanceCheck check_instance(const ProblemInstance& instance, int levels);

}  // namespace wbtune::evaluation
