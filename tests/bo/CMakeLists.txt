wbtune_add_test(test_bo
  SOURCES
    test_gaussian_process.cpp
    test_marginal_likelihood.cpp
    test_acquisition.cpp
    test_search_space.cpp
    test_initial_design.cpp
    test_optimizer_paper.cpp
    test_optimizer_default.cpp
    test_optimizer_state.cpp
    test_bad_input.cpp
    test_grid_posterior.cpp
    test_output_transform.cpp
    test_failure_imputation.cpp
    test_no_collapse.cpp
    test_stop_at_repeat.cpp
    test_failure_classifier.cpp
    test_safe_search.cpp
    test_batch_proposal.cpp
    test_trust_region.cpp
    test_settings.cpp
  DEPS wbtune_bo wbtune_record
  TIMEOUT 120)
