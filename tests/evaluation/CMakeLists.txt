wbtune_add_test(test_evaluation
  SOURCES test_problem_family.cpp test_run_statistics.cpp test_process_pool.cpp test_sample_efficiency.cpp
  DEPS wbtune_evaluation
  TIMEOUT 300)
