// The MPI launcher's environment (mpi_pool.hpp); built with and without MPI.
#include "wbtune/evaluation/mpi_pool.hpp"

#include <cstdlib>
#include <string>

namespace wbtune::evaluation {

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

}  // namespace wbtune::evaluation
