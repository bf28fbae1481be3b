#pragma once
// Space-filling starting points in the unit cube, taken before the GP has anything to say.
#include "wbtune/bo/random.hpp"

#include <Eigen/Core>

#include <string>

namespace wbtune::bo {

enum class InitialDesignType {
  none,             // only the caller's default point (the paper: exactly one sample)
  sobol,            // digitally shifted Sobol points (up to 21 dimensions)
  latin_hypercube,  // one point per stratum in every dimension, randomly paired
  uniform_random,
};

std::string to_string(InitialDesignType type);
InitialDesignType initial_design_type_from_string(const std::string& name);

// `count` rows of unit-cube points; draws from `random` (also for Sobol, for the shift).
Eigen::MatrixXd make_initial_design(InitialDesignType type, int count, int dimension, Random& random);

}  // namespace wbtune::bo
