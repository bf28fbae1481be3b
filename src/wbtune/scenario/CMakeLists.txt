wbtune_add_module(scenario
  SOURCES checked_file.cpp yaml_reader.cpp scenario_loader.cpp fault_injection.cpp trial_runner.cpp
  DEPS wbtune_trajectory wbtune_cost wbtune_simulation wbtune_control wbtune_bo yaml-cpp nlohmann_json::nlohmann_json)
