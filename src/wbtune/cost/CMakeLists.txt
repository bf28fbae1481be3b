wbtune_add_module(cost
  SOURCES
    cost_accumulator.cpp
    cost_normaliser.cpp
  DEPS wbtune_common Eigen3::Eigen)
