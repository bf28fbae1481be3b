wbtune_add_test(test_simulation
  SOURCES test_simulator.cpp test_closed_loop.cpp test_scene.cpp icub_setups.cpp
  DEPS wbtune_simulation wbtune_control wbtune_model
  TIMEOUT 300)
