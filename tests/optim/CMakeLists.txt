wbtune_add_test(test_optim
  SOURCES test_cmaes.cpp test_nlopt_optimizer.cpp test_make_optimizer.cpp
  DEPS wbtune_optim
  TIMEOUT 120)
