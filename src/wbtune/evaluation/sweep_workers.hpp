#pragma once
// Where the work items of a sample-efficiency sweep are computed: on the ranks of an MPI job
// when an MPI launcher started more than one (or WBTUNE_MPI=1), else in this machine's worker
// processes (--jobs). Both hand the results on in item order (parallel/), so the files written
// from them are the same either way. Ranks other than 0 never return: they compute what rank 0
// sends, then end their process.
#include "wbtune/evaluation/sweep_setup.hpp"
#include "wbtune/parallel/mpi_pool.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::evaluation {

// Computes items (SweepItem texts, work_items.hpp) and hands the results to on_done in item
// order; `name` names the batch of items in messages ("check", "run").
using Spread = std::function<void(const std::string& name, const std::vector<std::string>& items, const parallel::JobDone& on_done)>;

// The MPI job this process is a rank of; nullptr: this process alone, with the process pool.
// Throws wbtune::Error when ranks were started but MPI is not built in.
std::unique_ptr<parallel::MpiWorld> start_mpi(const SampleEfficiencyOptions& options);

// Ranks > 0: set up the same sweep, compute what rank 0 sends, then end this process (rank 0
// alone reports). A rank that cannot set up the sweep fails every item it gets, with why.
[[noreturn]] void serve_and_exit(std::unique_ptr<parallel::MpiWorld> world, const SampleEfficiencyOptions& options);

// Items over the ranks of `world`, or, when it is nullptr, over options.jobs worker processes
// whose scratch files go below `scratch`. The result keeps references to its arguments.
Spread make_spread(parallel::MpiWorld* world, const Sweep& sweep, const SampleEfficiencyOptions& options,
                   const std::filesystem::path& scratch);

}  // namespace wbtune::evaluation
