# libFuzzer targets, built only with -DWBTUNE_FUZZ=ON by clang (scripts/run-fuzz.sh, which also
# passes -fsanitize=fuzzer-no-link for coverage and WBTUNE_SANITIZE=ON for ASan + UBSan).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WBTUNE_FUZZ needs clang (libFuzzer); configure with CXX=clang++ (scripts/run-fuzz.sh)")
endif()

# The loader with its task and disturbance types, which build controller tasks and act on the
# simulation: the whole scenario module is linked (only load_scenario is fuzzed).
add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
target_link_libraries(fuzz_scenario_loader PRIVATE wbtune_scenario)
target_compile_definitions(fuzz_scenario_loader PRIVATE WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer)

# Seeds: the shipped scenarios and the bad-scenario corpus of tests/scenario, as files.
add_executable(write_scenario_seeds write_scenario_seeds.cpp)
target_include_directories(write_scenario_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/scenario)
target_link_libraries(write_scenario_seeds PRIVATE GTest::gtest)
target_compile_definitions(write_scenario_seeds PRIVATE WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(WBTUNE_FUZZ_DIR ${CMAKE_CURRENT_BINARY_DIR})
file(MAKE_DIRECTORY ${WBTUNE_FUZZ_DIR}/corpus)
add_test(NAME fuzz_scenario_loader_seeds COMMAND write_scenario_seeds ${WBTUNE_FUZZ_DIR}/seeds)
set_tests_properties(fuzz_scenario_loader_seeds PROPERTIES FIXTURES_SETUP scenario_seeds LABELS fuzz)
# 60 s of fuzzing; an input that runs over 10 s counts as a hang. New inputs go to corpus/,
# a crashing one to crash-* next to it (scripts/run-fuzz.sh prints how to replay it).
add_test(NAME fuzz_scenario_loader_60s
  COMMAND fuzz_scenario_loader -max_total_time=60 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict -artifact_prefix=${WBTUNE_FUZZ_DIR}/
          ${WBTUNE_FUZZ_DIR}/corpus ${WBTUNE_FUZZ_DIR}/seeds)
set_tests_properties(fuzz_scenario_loader_60s PROPERTIES FIXTURES_REQUIRED scenario_seeds LABELS fuzz TIMEOUT 300)

# A trial program's log read back and scored (scenario/executed_trial.hpp): 30 s from the logs of
# two real trials.
add_executable(fuzz_executed_log fuzz_executed_log.cpp)
target_link_libraries(fuzz_executed_log PRIVATE wbtune_scenario)
target_compile_definitions(fuzz_executed_log PRIVATE WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(fuzz_executed_log PRIVATE -fsanitize=fuzzer)
add_executable(write_log_seeds write_log_seeds.cpp)
target_link_libraries(write_log_seeds PRIVATE wbtune_scenario)
target_compile_definitions(write_log_seeds PRIVATE WBTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
file(MAKE_DIRECTORY ${WBTUNE_FUZZ_DIR}/log_corpus)
add_test(NAME fuzz_executed_log_seeds COMMAND write_log_seeds ${WBTUNE_FUZZ_DIR}/log_seeds)
set_tests_properties(fuzz_executed_log_seeds PROPERTIES FIXTURES_SETUP log_seeds LABELS fuzz)
add_test(NAME fuzz_executed_log_30s
  COMMAND fuzz_executed_log -max_total_time=30 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -max_len=200000
          -artifact_prefix=${WBTUNE_FUZZ_DIR}/log- ${WBTUNE_FUZZ_DIR}/log_corpus ${WBTUNE_FUZZ_DIR}/log_seeds)
set_tests_properties(fuzz_executed_log_30s PROPERTIES FIXTURES_REQUIRED log_seeds LABELS fuzz TIMEOUT 300)
