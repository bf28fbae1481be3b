#pragma once
// Experience in the sample-efficiency sweep (sample_efficiency.hpp):
//   learn_into FILE   every run appends its trials, in its instance's context, to the store
//                     FILE (experience/experience_store.hpp); worker processes and MPI ranks
//                     write it at once. The tuning range builds a store so.
//   warm_from FILE    every optimiser O runs a second time on the same runs (same seeds and
//                     reflections) as "O+experience", warm-started from the store
//                     (experience/warm_start_optimizer.hpp), so cold and warm stand side by
//                     side in every table, figure and pairwise comparison.
// A store of another scenario is refused before any run (StoreRefused, naming what differs), as
// is a warm store without a trial to learn from.
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/problem_family.hpp"
#include "wbtune/experience/experience_store.hpp"

#include <string>
#include <vector>

namespace wbtune::evaluation {

inline constexpr const char* kWarmSuffix = "+experience";

bool is_warm_variant(const std::string& optimizer);
std::string cold_optimizer(const std::string& optimizer);  // without the suffix
// The optimisers a sweep runs: `optimizers`, then each + kWarmSuffix when warm_from is set.
std::vector<std::string> swept_optimizers(const std::vector<std::string>& optimizers, const std::string& warm_from);

// The checks above, on the sweep's base scenario.
void check_experience_stores(const scenario::Scenario& base, const std::string& learn_into, const std::string& warm_from);
// The warm start from `store`, whose trials a process reads once.
OptimizerWrap warm_start_from(const std::string& store);
// The warm start from these trials (kept by reference: they must outlive the runs).
OptimizerWrap warm_start_with(const std::vector<experience::StoredTrial>& trials);
// Appends `run`'s trials to `store` as one run of its own.
void learn_run(const std::string& store, const ProblemInstance& instance, const BenchmarkRun& run);

}  // namespace wbtune::evaluation
