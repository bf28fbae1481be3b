#pragma once
// The sample-efficiency benchmark (`wbtune bench sample-efficiency`): instances of a problem
// family are generated and checked (instance_check.hpp), then every optimiser runs on every
// valid instance (benchmark_run.hpp), in worker processes (process_pool.hpp) or, under
// `mpirun -np K` (K > 1) with MPI built in, on K MPI ranks (mpi_pool.hpp; the other ranks
// compute, then end their process inside this call; rank 0 alone writes and returns). Results
// are written in item order, so both ways give the same files apart from wall-clock fields.
// Written to the output folder:
//   instances.jsonl      one line per generated instance (reused checks first, then the others
//                        in instance order, each once it and those before it have ended)
//   runs.jsonl           one line per run, in run order (instance, then repeat, then optimiser),
//                        as soon as it and the runs before it have ended: every trial's omega (the
//                        omega that ran, also with --reflect), objective, success; "repeat" when
//                        --repeats > 1, "reflected_axes" with --reflect
//   summary.json         per optimiser: success_rate, median_trials_to_success, quartiles,
//                        success rate and median best cost after k trials, wall time; the rules
//   summary.csv          one row per optimiser (the scalar figures)
//   summary.md           the same as a Markdown table
//   success_rate.png     success rate vs optimisation trials, one line per optimiser (gnuplot;
//                        success_rate.gp and success_rate.dat stay next to it)
//   runtime_ecdf.png     fraction of runs solved within k trials per optimiser over its 95 %
//                        bootstrap band (runtime_ecdf.gp/.dat beside it)
//   failed_trials.png    mean failed trials per run (falls, QP, other), before the first
//                        success and over the run (failed_trials.gp/.dat beside it)
// Run seeds: every optimiser gets the same seed on one run (instance, repeat). Repeat 0 gets the
// range's stream seed + instance index (so --repeats 1 is the benchmark as it always was);
// repeat r > 0 gets mix64 (box_reflection.hpp) of (stream seed, instance, r), its top bit
// cleared in the tuning range and set in the held-out one, so no repeat of one range reaches a
// seed of the other, and within a range the repeats' seeds are 63-bit hashes, apart from each
// other and from repeat 0's seed + index but by chance (tested on a few hundred).
// Reflections (--reflect): each run flips the axes draw_reflected_axes(run seed) gives, the
// same for every optimiser on that run (benchmark_run.hpp).
// Held-out check: the instances used while choosing the default preset's rules (the tuning
// range: instance seed = --seed) are kept apart from a second range drawn from seed + 2^63
// (held_out), a stream no tuning seed (0 .. 2^63 - 1) reaches; it is measured only at the end.
// Instance checks are deterministic (they depend on the scenario file, the instance's
// parameters and the grid levels, not on the optimisers or the failure cost), so a check
// found in an earlier run's instances.jsonl (reuse_checks) with the same three is taken
// from there instead of being simulated again.
#include "wbtune/evaluation/problem_family.hpp"
#include "wbtune/record/benchmark_summary.hpp"

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// The most --repeats a sweep takes (a bound against a typo, far beyond what the tables need).
constexpr int kMaxRepeats = 1000;

struct SampleEfficiencyOptions {
  Family family = Family::obstacle;
  std::string scenario_file;             // empty: the family's shipped scenario
  int instances = 10;                    // generated (and checked) instances
  int budget = 30;                       // optimisation trials per run after the nominal one
  int repeats = 1;                       // runs per instance and optimiser, 1..kMaxRepeats, each with its own seed
  bool reflect = false;                  // each run flips axes of the box for the optimisers (see above)
  std::vector<std::string> optimizers;   // benchmark_optimizers() names
  int jobs = 1;                          // worker processes
  std::uint64_t seed = 1;
  std::string out_dir;
  bool full_budget = false;              // keep running after the first success
  int batch = 1;                         // points proposed at a time (as optimize --parallel N), 1..budget
  int check_levels = 0;                  // grid levels of the instance check; 0: check_levels(family)
  bool held_out = false;                 // instances from the held-out range (see above)
  std::string bo_overrides;              // JSON text of an object merged into the scenario's bo block (every BO run); empty: none
  std::optional<double> failure_cost;   // replaces the scenario's termination.failure_cost
  std::string reuse_checks;              // an earlier instances.jsonl; empty: run every check
  std::string learn_into;                // experience store every run appends to (experience_runs.hpp); empty: none
  std::string warm_from;                 // experience store: every optimiser also runs warm from it, as NAME+experience
  std::string gnuplot = "gnuplot";
  std::ostream* progress = nullptr;      // one line per finished check and run
};

// The seed the instances are drawn from: `seed` itself, or seed + 2^63 for the held-out range.
std::uint64_t instance_stream_seed(std::uint64_t seed, bool held_out);
// The seed of every optimiser's run on instance `instance`, repeat `repeat` (see above: repeat
// 0 is that range's stream seed + the index). A held-out run so shares neither its instance
// nor its optimiser's random draws (the default preset's design points) with a tuning run.
std::uint64_t run_seed(std::uint64_t seed, bool held_out, int instance, int repeat = 0);

// Returns the summary (also written as summary.json, record/benchmark_summary.hpp). Throws
// wbtune::Error for bad options (bo_overrides that is not JSON text of an object), an
// unwritable output folder, or an MPI launcher with K > 1 ranks when MPI is not built in;
// failed runs are results (errors are counted per optimiser). options.jobs is ignored on MPI
// ranks (each runs one item at a time).
record::BenchmarkSummary run_sample_efficiency(const SampleEfficiencyOptions& options);

}  // namespace wbtune::evaluation
