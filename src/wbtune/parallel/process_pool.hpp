#pragma once
// Runs independent jobs in parallel worker processes: each job is a fork() of the calling
// process (so it inherits the loaded scenarios and needs no command line), computes one text
// (the caller's own serialised result: the pool moves opaque text, no format of its own),
// writes it to a file in a scratch folder and exits; the parent starts up to `workers`
// children at a time and hands each result to on_done as soon as that child ends, in order of
// completion. Simulations in separate processes cannot disturb each other, and a crash takes
// down one job, not the benchmark. The calling process should hold no threads of its own
// while the pool runs (fork copies only the calling thread).
// A job's JobResult holds its text, or, in `error`, why there is none:
//   - the job threw: the exception's what() ("unknown exception" when it has no message);
//   - its process crashed or was killed: "the worker process of NAME job K killed by signal
//     9 (Killed)" (or "exited with code C" when it ended without writing its result);
//   - its result file was unreadable: "FILE: unreadable result of NAME job K (...)";
//   - waitpid() failed: "waitpid() failed for the worker process of NAME job K: ...".
// One job in one child process (start_child / poll_child / wait_child / stop_child) is the
// same step the pool takes, for callers that wait for other things too (mpi_pool.hpp, the
// batches of optimize --parallel: optim/trial_batch.hpp). A child dies with its parent, even
// when the parent is killed with SIGKILL (PR_SET_PDEATHSIG), so no orphan goes on writing.
// in_item_order turns a completion-order JobDone into one called in job order 0, 1, 2, ...
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

namespace wbtune::parallel {

// What one job gave back: its text, or why there is none.
struct JobResult {
  std::string value;  // the text the job returned (empty when it failed)
  std::string error;  // non-empty when the job threw, its process crashed or was killed, or its result was unreadable
  bool ok() const { return error.empty(); }
};

// Runs in a forked child; returns the job's result as text (any bytes).
using Job = std::function<std::string(int index)>;
using JobDone = std::function<void(int index, const JobResult& result)>;

// The workers to start for `requested` (--jobs): at most the machine's online cores, unless the
// environment says WBTUNE_JOBS_OVERSUBSCRIBE=1; a capped request is explained on `note`.
// Throws wbtune::Error when requested < 1.
int worker_count(int requested, std::ostream* note);

// Jobs 0..count-1, on worker_count(workers, &std::cerr) processes, their result files in
// scratch_dir (made when missing). Throws wbtune::Error when workers < 1, the scratch folder
// cannot be made, or fork() fails. Reaps every child it started before returning or throwing.
void run_in_processes(int count, int workers, const std::filesystem::path& scratch_dir, const std::string& name,
                      const Job& job, const JobDone& on_done);

// A job running in a forked child; its result file is `file`.
struct ChildJob {
  pid_t pid = -1;
  int index = -1;
  std::string name;
  std::filesystem::path file;
};

// Forks a child that runs job(index) and writes its result below scratch_dir (which must exist).
// Throws wbtune::Error when fork() fails.
ChildJob start_child(const Job& job, int index, const std::filesystem::path& scratch_dir, const std::string& name);
// The child's result (an error as in run_in_processes) once it has ended, reaping it;
// nullopt while it runs. Never blocks.
std::optional<JobResult> poll_child(const ChildJob& child);
// Waits for the child to end and returns its result.
JobResult wait_child(const ChildJob& child);
// Sends SIGTERM and reaps the child (for cleanup after an error).
void stop_child(const ChildJob& child);

// A JobDone that hands results to `on_done` in index order 0, 1, 2, ... : a result that ends
// early is held until every result before it has been handed on. Files written by `on_done`
// are then the same whatever the order of completion.
JobDone in_item_order(JobDone on_done);

}  // namespace wbtune::parallel
