# tinyxml2 (Debian libtinyxml2-dev, which ships a CMake config) edits the MJCF of an imported
# URDF (urdf_import.cpp); MuJoCo 2.2.2 has no model-editing API.
find_package(tinyxml2 REQUIRED CONFIG)
wbtune_add_module(model
  SOURCES name_suggestions.cpp robot_description.cpp robot_model.cpp kinematics.cpp dynamics.cpp urdf_import.cpp
  DEPS wbtune_common wbtune_io mujoco::mujoco Eigen3::Eigen tinyxml2::tinyxml2)
