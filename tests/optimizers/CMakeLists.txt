# The optimisers behind the ask-tell interface and their registry (identity, names, settings).
wbtune_add_test(test_optimizers
  SOURCES test_cmaes.cpp test_nlopt_optimizer.cpp test_make_optimizer.cpp test_optimizer_registry.cpp
  DEPS wbtune_optimizers wbtune_evaluation
  TIMEOUT 120)
