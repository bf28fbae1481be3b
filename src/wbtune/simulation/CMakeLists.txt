wbtune_add_module(simulation
  SOURCES simulator.cpp
  DEPS wbtune_control wbtune_model mujoco::mujoco)
