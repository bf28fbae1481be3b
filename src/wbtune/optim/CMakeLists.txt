wbtune_add_module(optim
  SOURCES optimizer.cpp task_optimization.cpp
  DEPS wbtune_scenario wbtune_bo wbtune_cost nlohmann_json::nlohmann_json)
