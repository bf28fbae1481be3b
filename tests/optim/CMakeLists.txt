wbtune_add_test(test_optim
  SOURCES test_trial_score.cpp test_results_folder.cpp test_trial_item.cpp
  DEPS wbtune_optim
  TIMEOUT 120)
