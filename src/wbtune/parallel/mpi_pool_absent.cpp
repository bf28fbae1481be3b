// MpiWorld in a build without MPI (WBTUNE_MPI=OFF): it cannot be started.
#include "wbtune/common/error.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/parallel/mpi_pool.hpp"

namespace wbtune::parallel {

MpiWorld::MpiWorld() {
  throw Error(
      "this wbtune was built without MPI (CMake option WBTUNE_MPI=OFF or no MPI found); install libopenmpi-dev "
      "(scripts/install-deps.sh) and rebuild with -DWBTUNE_MPI=ON, or run without mpirun (use --jobs N on one machine)");
}

MpiWorld::~MpiWorld() = default;

void MpiWorld::run_items(const std::string&, const std::vector<std::string>&, const ItemJob&, const JobDone&) {}

void MpiWorld::serve(const ItemJob&) {}

void MpiWorld::stop_workers() noexcept {}

}  // namespace wbtune::parallel
