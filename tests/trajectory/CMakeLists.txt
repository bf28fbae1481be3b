wbtune_add_test(test_trajectory
  SOURCES
    test_waypoint_trajectory.cpp
    test_orientation_trajectory.cpp
    test_optimizable_trajectory.cpp
  DEPS wbtune_trajectory
  TIMEOUT 60)
