# Scenarios: the YAML format, its task and disturbance types (each registered once), and one
# trial of a scenario as a sequence of named steps.
wbtune_add_module(scenario
  SOURCES scenario_reading.cpp scenario_loader.cpp
          task_registry.cpp tasks/position_task_type.cpp tasks/orientation_task_type.cpp tasks/com_task_type.cpp
          tasks/posture_task_type.cpp tasks/joint_posture_task_type.cpp
          disturbance_registry.cpp disturbances/scene_names.cpp disturbances/obstacle.cpp disturbances/payload.cpp
          disturbances/push.cpp disturbances/model_error.cpp disturbances/actuator_fault.cpp scenario_context.cpp
          fault_injection.cpp trial_tasks.cpp trial_log.cpp trial_scoring.cpp trial_reference.cpp executed_trial.cpp trial_runner.cpp
  DEPS wbtune_io wbtune_record wbtune_trajectory wbtune_cost wbtune_simulation wbtune_control wbtune_optimizers yaml-cpp nlohmann_json::nlohmann_json)
