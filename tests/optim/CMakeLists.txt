wbtune_add_test(test_optim
  SOURCES test_cmaes.cpp test_nlopt_optimizer.cpp test_make_optimizer.cpp test_optimizer_registry.cpp test_trial_score.cpp test_results_folder.cpp
  DEPS wbtune_optim wbtune_evaluation
  TIMEOUT 120)
