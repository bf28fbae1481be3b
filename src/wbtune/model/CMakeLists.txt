wbtune_add_module(model
  SOURCES name_suggestions.cpp robot_description.cpp robot_model.cpp kinematics.cpp dynamics.cpp
  DEPS wbtune_common wbtune_io mujoco::mujoco Eigen3::Eigen)
