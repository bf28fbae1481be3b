#pragma once
// The work items of a sample-efficiency sweep and their results, as the text the worker pool
// carries (parallel/process_pool.hpp, parallel/mpi_pool.hpp): an item is a record::SweepItem
// (check instance i, or run one optimiser on it), its result the text of an InstanceCheck or a
// BenchmarkRun (record/). compute_item is what a worker process or an MPI rank runs; the
// *_result functions turn what the pool gave back, a result or why there is none, into the
// record the benchmark writes, so a failed item is a dropped check or a failed run, never a
// lost line.
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/instance_check.hpp"
#include "wbtune/evaluation/sweep_setup.hpp"
#include "wbtune/parallel/process_pool.hpp"
#include "wbtune/record/sweep_item.hpp"

#include <cstdint>
#include <string>

namespace wbtune::evaluation {

using record::SweepItem;

// Instance i's check, and optimiser `optimizer`'s run on it with `seed` (the caller sets the
// item's repeat in a sweep of several). A run item is computed with the options' budget,
// batch, full_budget and reflect, the same on every process.
SweepItem check_item(const Sweep& sweep, int i);
SweepItem run_item(const Sweep& sweep, int i, const std::string& optimizer, std::uint64_t seed);

// Runs the simulations of `item` (a SweepItem's text) and returns its result's text. Throws
// wbtune::Error when the item is unreadable, names an instance this process did not generate,
// or carries other parameters than this process drew for it (another scenario file).
std::string compute_item(const Sweep& sweep, const SampleEfficiencyOptions& options, const std::string& item);

// A check item's result; a failed job (or an unreadable result) gives a dropped check whose
// reason starts "dropped: the check could not run (".
InstanceCheck check_result(const parallel::JobResult& result);
// A run item's result; a failed job (or an unreadable result) gives a run with end_reason
// "error" and the error, for the optimiser, instance, repeat and seed of `item` (without
// reflected_axes: the job that would have drawn them did not report).
BenchmarkRun run_result(const SweepItem& item, int budget, const parallel::JobResult& result);

}  // namespace wbtune::evaluation
