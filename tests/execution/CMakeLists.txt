# Trials run outside wbtune: the bad-log corpus, the reference files, the command route against
# wbtune's own rollout (through the real executable's play-trial).
wbtune_add_test(test_execution
  SOURCES test_executed_trial.cpp test_reference_files.cpp test_command_executor.cpp
  DEPS wbtune_execution wbtune_optim nlohmann_json::nlohmann_json
  TIMEOUT 600)
target_compile_definitions(test_execution PRIVATE WBTUNE_BINARY="$<TARGET_FILE:wbtune>"
                                                  WBTUNE_JOINT_PD_ROBOT="$<TARGET_FILE:joint_pd_robot>")
add_dependencies(test_execution wbtune joint_pd_robot)
