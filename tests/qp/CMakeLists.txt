# QP solver tests. ALGLIB (GPL) is the reference solver here and is never linked into the library.
add_library(wbtune_qp_test_support STATIC qp_test_support.cpp)
target_include_directories(wbtune_qp_test_support PUBLIC /usr/include/libalglib ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wbtune_qp_test_support PUBLIC wbtune_qp alglib)

wbtune_add_test(test_qp
  SOURCES test_qp_random.cpp test_qp_degenerate.cpp test_qp_failures.cpp test_qp_warm_start.cpp
          test_qp_io.cpp test_qp_recorded.cpp test_qp_direct_warm_start.cpp test_active_set_kkt.cpp
          test_dense_cholesky.cpp
  DEPS wbtune_qp_test_support
  TIMEOUT 120)

# The controller QP shapes of random_qp.hpp (what `bench qp` times) against the QPs the
# controller builds for their scenarios: its own binary, as it needs the controller, the robot
# models and the scenario loader, which the solver's tests do not.
wbtune_add_test(test_qp_shapes
  SOURCES test_controller_shapes.cpp
  DEPS wbtune_scenario
  TIMEOUT 120)

# Writes the controller-structured problems of tests/qp/data (run by hand, not a test).
add_executable(qp_make_recorded_problems make_recorded_problems.cpp)
target_link_libraries(qp_make_recorded_problems PRIVATE wbtune_qp_test_support)
target_compile_definitions(qp_make_recorded_problems PRIVATE WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
