wbtune_add_test(test_model
  SOURCES test_robot_model.cpp test_kinematics.cpp test_dynamics.cpp test_allocations.cpp test_bad_descriptions.cpp
  DEPS wbtune_model
  TIMEOUT 120)
# Separate from test_model: the URDF import tests need tinyxml2 only through wbtune_model.
wbtune_add_test(test_urdf_import
  SOURCES test_urdf_import.cpp
  DEPS wbtune_model
  TIMEOUT 120)
