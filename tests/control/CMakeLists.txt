wbtune_add_test(test_control
  SOURCES test_tasks.cpp test_friction_cone.cpp test_formulation.cpp test_fallback.cpp test_zero_skipping_products.cpp
  DEPS wbtune_control wbtune_model wbtune_qp
  TIMEOUT 120)
