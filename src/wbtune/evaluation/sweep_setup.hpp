#pragma once
// The set-up of a sample-efficiency sweep (sample_efficiency.hpp), the same on every process
// and MPI rank: the options checked, the output folder made, and the sweep itself built from
// the options alone (the base scenario with the options' failure cost and BO overrides, the
// instances, the grid levels of the checks). Deterministic, so any process can compute any
// work item (work_items.hpp) of the sweep.
// Errors are wbtune::Error naming the flag and the value (--budget, --bo-overrides, ...).
#include "wbtune/evaluation/problem_family.hpp"
#include "wbtune/evaluation/sample_efficiency.hpp"

#include <vector>

namespace wbtune::evaluation {

struct Sweep {
  scenario::Scenario base;
  std::vector<ProblemInstance> instances;
  int levels = 0;  // grid levels of the instance checks (0: the family's witnesses)
};

// Throws for an option out of range (--repeats: 1..kMaxRepeats), an unknown or repeated
// optimiser, bo_overrides that is not JSON text of an object, or no output folder. Touches nothing.
void check_options(const SampleEfficiencyOptions& options);
// Creates options.out_dir (and its parents); throws when it cannot.
void make_out_dir(const SampleEfficiencyOptions& options);
// Loads the base scenario and draws the instances; throws for a bad --failure-cost,
// --bo-overrides the scenario refuses, an optimiser that cannot run on the family, or
// --check-levels given to a family checked with witnesses.
Sweep prepare_sweep(const SampleEfficiencyOptions& options);

}  // namespace wbtune::evaluation
