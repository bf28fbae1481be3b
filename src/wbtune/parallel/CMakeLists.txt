# Independent jobs run at the same time: forked worker processes on this machine
# (process_pool.hpp) and, with WBTUNE_MPI, the ranks of an MPI job on one host or many
# (mpi_pool.hpp). Both move opaque texts: the callers serialise their own items and results.
# Below optim/, whose batches of trials use both, and evaluation/, whose sweeps do.
if(WBTUNE_MPI)
  set(WBTUNE_MPI_POOL_SOURCE mpi_pool.cpp)
else()
  set(WBTUNE_MPI_POOL_SOURCE mpi_pool_absent.cpp)
endif()
wbtune_add_module(parallel
  SOURCES process_pool.cpp result_text.cpp mpi_launch.cpp ${WBTUNE_MPI_POOL_SOURCE}
  DEPS wbtune_common wbtune_io)
if(WBTUNE_MPI)
  target_link_libraries(wbtune_parallel PRIVATE MPI::MPI_C)
  # MPI's C API only: without these, Open MPI's mpi.h pulls in its (removed from MPI-3) C++ bindings.
  target_compile_definitions(wbtune_parallel PRIVATE WBTUNE_HAVE_MPI OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
