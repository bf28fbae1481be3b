#pragma once
// Work items spread over the ranks of an MPI job (`mpirun -np K wbtune ...`, one host or many).
// Every rank runs the same program with the same options, so each can compute any item from a
// description alone. Descriptions and results are opaque texts (the caller's own serialised
// records, any bytes), as with the process pool. Rank 0 hands out item descriptions one at a
// time to the ranks that are free (itself included), collects each result over MPI and hands
// it to on_done in item order 0, 1, 2, ..., not completion order, so the files rank 0 writes
// are the same as with the process pool (process_pool.hpp). Ranks other than 0 write no
// files; they serve items until rank 0 ends the job.
// On every rank an item runs in a forked child process (start_child), so a crash of the
// simulation kills the child only and the rank reports the item as failed: its JobResult's
// error is the process pool's (process_pool.hpp), on ranks > 0 preceded by "MPI rank R on
// HOST: "; a result message rank 0 cannot read gives "MPI rank R sent an unreadable result
// (...)". The death of a rank process itself ends the whole job: Open MPI aborts all ranks
// (files written so far by rank 0 stay).
// Built without MPI (WBTUNE_MPI=OFF) MpiWorld's constructor throws wbtune::Error; the launcher
// detection still works, so a caller can refuse to run a whole sweep on every rank.
#include "wbtune/parallel/process_pool.hpp"

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::io {
class ScratchFolder;
}

namespace wbtune::parallel {

// Whether this build has MPI (the WBTUNE_MPI CMake option).
bool mpi_built_in();

// The number of ranks an MPI launcher announced in the environment: OMPI_COMM_WORLD_SIZE
// (Open MPI's mpirun), PMI_SIZE (MPICH, srun --mpi=pmi2), SLURM_STEP_NUM_TASKS with PMIX_RANK
// (srun --mpi=pmix); 0 when none. The environment variable WBTUNE_MPI=0 makes it 0.
int mpi_launcher_size();

// Whether the environment asks for MPI explicitly (WBTUNE_MPI=1).
bool mpi_requested();

class MpiWorld;

// The MPI job this process belongs to, when an MPI launcher started more than one rank (or
// WBTUNE_MPI=1 asks for MPI); nullptr otherwise: the caller runs alone, on `alone` (e.g.
// "this machine's process pool (--jobs 2)"), which `note` is told when one rank was started.
// Throws wbtune::Error when ranks were started but MPI is not built in: each rank would do
// `work` (e.g. "the whole sweep") and write the same files.
std::unique_ptr<MpiWorld> join_mpi_job(const std::string& work, const std::string& alone, std::ostream* note);

// Computes the result text of one item from its description text; runs in a forked child.
using ItemJob = std::function<std::string(const std::string& item)>;

// MPI for the life of this object: MPI_Init on construction, MPI_Finalize on destruction (on
// rank 0 after telling the other ranks to stop and taking in their last results). At most one
// per process. Throws wbtune::Error when MPI is not built in, was already started, or fails.
class MpiWorld {
 public:
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::string& host() const { return host_; }

  // Rank 0 only: items 0..n-1 over all ranks; results to on_done in item order. A result has
  // an error when the item threw, its child crashed or the message was unreadable. Throws
  // wbtune::Error when `name` holds a newline (it travels on a line of its own).
  void run_items(const std::string& name, const std::vector<std::string>& items, const ItemJob& job, const JobDone& on_done);
  // Ranks > 0: runs the items rank 0 sends until it says stop.
  void serve(const ItemJob& job);

 private:
  void stop_workers() noexcept;
  int rank_ = 0;
  int size_ = 1;
  std::string host_;
  std::unique_ptr<io::ScratchFolder> scratch_;  // per rank, below the system's temporary folder
  std::vector<int> busy_;          // rank 0: the item each rank works on, -1 when free
  bool stopped_ = false;
};

}  // namespace wbtune::parallel
