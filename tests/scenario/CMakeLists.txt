wbtune_add_test(test_scenario
  SOURCES test_scenario_loader.cpp test_obstacle_scenario.cpp test_resume_and_determinism.cpp test_heavy_weight_scenario.cpp
          test_fault_injection.cpp test_stop_request.cpp test_disturbance_scenarios.cpp test_strider_scenarios.cpp
          test_parallel_trials.cpp test_torque_path_disturbances.cpp test_scenario_context.cpp ../simulation/icub_setups.cpp
  DEPS wbtune_scenario wbtune_optim
  TIMEOUT 600)
