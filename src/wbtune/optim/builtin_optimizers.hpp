#pragma once
// The optimisers defined in optimizer.cpp (Bayesian optimisation, random search), built for
// the registry (optimizer_registry.cpp); everyone else goes through make_optimizer.
#include "wbtune/optim/optimizer.hpp"

#include <memory>
#include <string>

namespace wbtune::optim {

// BO (bo/) with `preset` ("paper" | "default"), the request's bo_overrides and, for the grid
// search without its own steps, the request's grid resolution. Throws Error for a bad preset.
std::unique_ptr<Optimizer> make_bo_optimizer(const OptimizerRequest& request, const std::string& preset);
std::unique_ptr<Optimizer> make_random_search(const OptimizerRequest& request);

}  // namespace wbtune::optim
