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
endfunction()

# wbtune_source_dir_for(a.cpp ...)
#   Gives those files of the calling folder WBTUNE_SOURCE_DIR, the checkout's absolute path.
#   Only the files that read it get it: ccache hashes the compiler's command line, so a file
#   compiled with it never reuses a compilation made in a checkout at another path (another
#   worktree, the clones of scripts/check-clone-paths.sh); every other file does. A file that
#   needs it without it fails to compile, naming WBTUNE_SOURCE_DIR.
function(wbtune_source_dir_for)
  set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_DEFINITIONS WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# wbtune_add_test(NAME SOURCES a.cpp DEPS target... [TIMEOUT seconds])
#   GoogleTest executable; every TEST becomes one ctest entry. Every file of a test has
#   WBTUNE_SOURCE_DIR (the test support headers read it).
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
