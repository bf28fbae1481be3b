wbtune_add_module(trajectory
  SOURCES
    waypoint_validation.cpp
    waypoint_trajectory.cpp
    waypoint_timing.cpp
    orientation_trajectory.cpp
    optimizable_trajectory.cpp
  DEPS wbtune_common Eigen3::Eigen)
