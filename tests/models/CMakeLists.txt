wbtune_add_test(test_icub_models
  SOURCES test_icub_models.cpp
  DEPS mujoco::mujoco Eigen3::Eigen
  TIMEOUT 120)
wbtune_add_test(test_strider_models
  SOURCES test_strider_models.cpp
  DEPS mujoco::mujoco Eigen3::Eigen yaml-cpp
  TIMEOUT 120)
