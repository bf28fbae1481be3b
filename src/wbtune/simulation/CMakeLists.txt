wbtune_add_module(simulation
  SOURCES scene.cpp simulator.cpp
  DEPS wbtune_control wbtune_model mujoco::mujoco)
