# wbtune_add_module(NAME SOURCES a.cpp b.cpp DEPS target...)
#   Static library wbtune_NAME; headers are included as "wbtune/NAME/x.hpp".
function(wbtune_add_module name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_library(wbtune_${name} STATIC ${A_SOURCES})
  # Linked into the Python module (a shared object) as well: always position-independent, so
  # switching WBTUNE_PYTHON (main-job.sh and run-tests.sh share build/) recompiles nothing.
  set_target_properties(wbtune_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(wbtune_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(wbtune_${name} PUBLIC ${A_DEPS})
  target_compile_definitions(wbtune_${name} PUBLIC WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# wbtune_add_test(NAME SOURCES a.cpp DEPS target... [TIMEOUT seconds])
#   GoogleTest executable; every TEST becomes one ctest entry.
function(wbtune_add_test name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${A_TIMEOUT}
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()
