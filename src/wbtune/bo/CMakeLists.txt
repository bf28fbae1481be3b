# Bayesian optimisation engine: knows nothing of robots, only of a bounded box and a cost, and
# nothing of files: its settings and saved state are plain structs, their JSON forms in record/.
wbtune_add_module(bo
  SOURCES
    search_space.cpp
    grid.cpp
    grid_posterior.cpp
    sobol_sequence.cpp
    initial_design.cpp
    kernel.cpp
    incremental_cholesky.cpp
    gaussian_process.cpp
    marginal_likelihood.cpp
    hyperparameter_policy.cpp
    output_transform.cpp
    failure_imputation.cpp
    failure_classifier.cpp
    safe_search.cpp
    acquisition.cpp
    acquisition_search.cpp
    trust_region.cpp
    stopping_criteria.cpp
    settings.cpp
    settings_check.cpp
    bayesian_optimizer.cpp
    batch_proposal.cpp
  DEPS wbtune_common Eigen3::Eigen ${WBTUNE_NLOPT})
