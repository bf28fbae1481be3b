wbtune_add_test(test_model
  SOURCES test_robot_model.cpp test_kinematics.cpp test_dynamics.cpp test_allocations.cpp
  DEPS wbtune_model
  TIMEOUT 120)
