wbtune_add_test(test_cost
  SOURCES test_cost.cpp
  DEPS wbtune_cost
  TIMEOUT 60)
