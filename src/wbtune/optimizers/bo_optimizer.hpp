#pragma once
// Bayesian optimisation (bo/) behind the Optimizer interface, for the registry's "bo" row: the
// paper's Algorithm 1 or the default preset, with the settings block of the identity on top.
#include "wbtune/optimizers/optimizer.hpp"

#include <memory>
#include <string>
#include <vector>

namespace wbtune::optimizers {

// Throws Error for a settings block record::bo_settings_from_json refuses (naming the setting), and,
// for the paper's grid search, a grid beyond its budget (about 8 variables).
std::unique_ptr<Optimizer> make_bo_optimizer(const OptimizerRequest& request);
// What make_bo_optimizer refuses about the request's problem (the paper grid's budget), checked
// without building anything.
void check_bo_problem(const OptimizerRequest& request);
// What make_bo_optimizer checks of a settings block alone (no problem yet): the scenario loader's check.
void check_bo_settings(const std::string& settings, const std::string& preset);
// The presets bo/settings.hpp defines, the default first.
const std::vector<std::string>& bo_presets();

}  // namespace wbtune::optimizers
