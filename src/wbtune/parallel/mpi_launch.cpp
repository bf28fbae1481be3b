// The MPI launcher's environment (mpi_pool.hpp); built with and without MPI.
#include "wbtune/parallel/mpi_pool.hpp"

#include "wbtune/common/error.hpp"

#include <cstdlib>
#include <ostream>
#include <string>

namespace wbtune::parallel {

namespace {

int env_int(const char* name) {
  const char* text = std::getenv(name);
  if (!text || !*text) return 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return (*end == '\0' && value > 0 && value < (1L << 30)) ? static_cast<int>(value) : 0;
}

std::string env_text(const char* name) {
  const char* text = std::getenv(name);
  return text ? text : "";
}

}  // namespace

bool mpi_built_in() {
#ifdef WBTUNE_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int mpi_launcher_size() {
  if (env_text("WBTUNE_MPI") == "0") return 0;
  if (const int n = env_int("OMPI_COMM_WORLD_SIZE")) return n;
  if (const int n = env_int("PMI_SIZE")) return n;
  if (!env_text("PMIX_RANK").empty())
    if (const int n = env_int("SLURM_STEP_NUM_TASKS")) return n;
  return 0;
}

bool mpi_requested() { return env_text("WBTUNE_MPI") == "1"; }

std::unique_ptr<MpiWorld> join_mpi_job(const std::string& work, const std::string& alone, std::ostream* note) {
  const int launched = mpi_launcher_size();
  if (!mpi_requested() && launched <= 1) {
    if (launched == 1 && note) *note << "MPI: started with 1 rank; running on " << alone << std::endl;
    return nullptr;
  }
  if (!mpi_built_in())
    throw Error((launched > 1 ? "an MPI launcher started " + std::to_string(launched) + " ranks of wbtune"
                              : std::string("WBTUNE_MPI=1 asks for MPI")) +
                ", but this wbtune was built without MPI, so every rank would run " + work +
                " and write the same files; install libopenmpi-dev (scripts/install-deps.sh) and rebuild with "
                "-DWBTUNE_MPI=ON, or run without mpirun (on " + alone + ")");
  auto world = std::make_unique<MpiWorld>();
  if (world->size() > 1) return world;
  if (note) *note << "MPI: 1 rank; running on " << alone << std::endl;
  return nullptr;  // MPI_Finalize; the caller runs as without MPI
}

}  // namespace wbtune::parallel
