# The sample-efficiency evaluation: problem families generated from a seed, their validity
# check, benchmark runs of every optimiser in worker processes or on MPI ranks, statistics and
# summary files.
if(WBTUNE_MPI)
  set(WBTUNE_MPI_POOL_SOURCE mpi_pool.cpp)
else()
  set(WBTUNE_MPI_POOL_SOURCE mpi_pool_absent.cpp)
endif()
wbtune_add_module(evaluation
  SOURCES problem_family.cpp instance_check.cpp benchmark_run.cpp process_pool.cpp mpi_launch.cpp
          ${WBTUNE_MPI_POOL_SOURCE} run_statistics.cpp summary_files.cpp sample_efficiency.cpp
  DEPS wbtune_optim wbtune_scenario wbtune_report wbtune_bo nlohmann_json::nlohmann_json)
if(WBTUNE_MPI)
  target_link_libraries(wbtune_evaluation PRIVATE MPI::MPI_C)
  # MPI's C API only: without these, Open MPI's mpi.h pulls in its (removed from MPI-3) C++ bindings.
  target_compile_definitions(wbtune_evaluation PRIVATE WBTUNE_HAVE_MPI OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
