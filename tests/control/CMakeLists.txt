wbtune_add_test(test_control
  SOURCES test_tasks.cpp test_axis_subset_task.cpp test_friction_cone.cpp test_formulation.cpp test_fallback.cpp test_zero_skipping_products.cpp
          test_sole_contact.cpp
  DEPS wbtune_control wbtune_model wbtune_qp wbtune_qp_test_support
  TIMEOUT 120)
# Its own binary: it interposes malloc to count heap calls.
wbtune_add_test(test_control_allocations
  SOURCES test_build_allocations.cpp
  DEPS wbtune_control wbtune_model wbtune_qp
  TIMEOUT 120)
