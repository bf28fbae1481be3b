cmake_minimum_required(VERSION 3.25)
project(wbtune VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WBTUNE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WBTUNE_BUILD_TESTS "Build the test suite" ON)
option(WBTUNE_PYTHON "Build the Python module wbtune (pybind11, against /usr/bin/python3; python/)" ON)
option(WBTUNE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; see scripts/run-fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(WBTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2.2 REQUIRED)
find_package(NLopt REQUIRED)
# find_package(NLopt) may resolve to the C library's config (NLopt::nlopt) instead of the C++
# build's (NLopt::nlopt_cxx); <nlopt.hpp> (bo/) is a header-only wrapper of the C API (optimizers/),
# so either works.
if(TARGET NLopt::nlopt_cxx)
  set(WBTUNE_NLOPT NLopt::nlopt_cxx)
else()
  set(WBTUNE_NLOPT NLopt::nlopt)
endif()
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# MPI (Open MPI from Debian: libopenmpi-dev, openmpi-bin) spreads `wbtune bench
# sample-efficiency` and the batches of `optimize --parallel N` over the ranks of
# `mpirun -np K` (parallel/mpi_pool.hpp); without it everything builds and runs as before, on
# one machine's worker processes.
# FindMPI's C component needs the C language; the library is C++ and calls MPI's C API.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI COMPONENTS C QUIET)
endif()
option(WBTUNE_MPI "Spread benchmark sweeps and optimize batches over MPI ranks (ON by default when MPI is found)" ${MPI_C_FOUND})
if(WBTUNE_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "WBTUNE_MPI=ON but no MPI for C was found: install libopenmpi-dev (scripts/install-deps.sh) or pass -DWBTUNE_MPI=OFF")
endif()
message(STATUS "wbtune: MPI ranks for sweeps and batches (WBTUNE_MPI) ${WBTUNE_MPI}")

include(cmake/wbtune.cmake)
if(WBTUNE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Modules in data-flow order; each folder has its own CMakeLists.txt ("models" has only tests:
# the MJCF files under models/).
set(WBTUNE_MODULES common io models model trajectory qp control simulation cost bo record optimizers experience parallel optim scenario execution serve report evaluation bench cli)
foreach(module IN LISTS WBTUNE_MODULES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/wbtune/${module}/CMakeLists.txt)
    add_subdirectory(src/wbtune/${module})
  endif()
  if(WBTUNE_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/${module}/CMakeLists.txt)
    add_subdirectory(tests/${module})
  endif()
endforeach()
if(WBTUNE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# Example trial programs for trials run outside wbtune (examples/trial-programs/).
add_subdirectory(examples/trial-programs)
# The Python module is off under the sanitizers: an ASan-instrumented extension needs the ASan
# runtime loaded before the (uninstrumented) interpreter starts, i.e. LD_PRELOAD of libasan for
# every python process, and then reports CPython's own allocations as leaks. The C++ code it
# wraps is the same the sanitized C++ tests exercise.
if(WBTUNE_PYTHON AND NOT WBTUNE_SANITIZE)
  add_subdirectory(python)
elseif(WBTUNE_PYTHON)
  message(STATUS "wbtune: Python module not built under WBTUNE_SANITIZE (see CMakeLists.txt)")
endif()
