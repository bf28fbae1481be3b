# Who runs a trial: wbtune's own rollout in this process, or a program outside wbtune (a robot,
# another simulator) given the trial's reference in files and read back from its log.
wbtune_add_module(execution
  SOURCES trial_executor.cpp reference_files.cpp executed_series.cpp external_executor.cpp function_executor.cpp program_run.cpp command_executor.cpp
  DEPS wbtune_scenario wbtune_record wbtune_io nlohmann_json::nlohmann_json)
