# The executable: the CLI plus every command and benchmark file (they register themselves).
file(GLOB WBTUNE_COMMAND_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/wbtune/cli/*.cpp)
file(GLOB WBTUNE_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/wbtune/bench/*.cpp)
add_executable(wbtune ${WBTUNE_COMMAND_SOURCES} ${WBTUNE_BENCH_SOURCES})
# The benchmarks read the shipped scenarios (bench_output.hpp); the commands do not.
wbtune_source_dir_for(${WBTUNE_BENCH_SOURCES})
target_include_directories(wbtune PRIVATE ${PROJECT_SOURCE_DIR}/src)
# Link every module library that exists (WBTUNE_MODULES, top-level CMakeLists.txt); a command
# uses what it needs.
set(WBTUNE_CLI_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json wbtune_common)
foreach(module IN LISTS WBTUNE_MODULES)
  if(TARGET wbtune_${module})
    list(APPEND WBTUNE_CLI_DEPS wbtune_${module})
  endif()
endforeach()
target_link_libraries(wbtune PRIVATE ${WBTUNE_CLI_DEPS})
set_target_properties(wbtune PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
