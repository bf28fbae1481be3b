#pragma once
// Uniform random search within the bounds, the simplest baseline, for the registry's "random" row.
#include "wbtune/optimizers/optimizer.hpp"

#include <memory>

namespace wbtune::optimizers {

std::unique_ptr<Optimizer> make_random_search(const OptimizerRequest& request);

}  // namespace wbtune::optimizers
