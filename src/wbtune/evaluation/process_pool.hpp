#pragma once
// Runs independent jobs in parallel worker processes: each job is a fork() of the calling
// process (so it inherits the loaded scenarios and needs no command line), computes one JSON
// value, writes it to a file in a scratch folder and exits; the parent starts up to `workers`
// children at a time and hands each result to on_done as soon as that child ends, in order of
// completion. Simulations in separate processes cannot disturb each other, and a crash takes
// down one job, not the benchmark. The calling process should hold no threads of its own
// while the pool runs (fork copies only the calling thread).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace wbtune::evaluation {

using Job = std::function<nlohmann::json(int index)>;
// result is the job's value, or {"error": "..."} when it threw, crashed or was killed.
using JobDone = std::function<void(int index, const nlohmann::json& result)>;

// The workers to start for `requested` (--jobs): at most the machine's online cores, unless the
// environment says WBTUNE_JOBS_OVERSUBSCRIBE=1; a capped request is explained on `note`.
// Throws wbtune::Error when requested < 1.
int worker_count(int requested, std::ostream* note);

// Jobs 0..count-1, on worker_count(workers, &std::cerr) processes. Throws wbtune::Error when workers < 1, the scratch folder cannot be made,
// or fork() fails. Reaps every child it started before returning or throwing.
void run_in_processes(int count, int workers, const std::filesystem::path& scratch_dir, const std::string& name,
                      const Job& job, const JobDone& on_done);

}  // namespace wbtune::evaluation
