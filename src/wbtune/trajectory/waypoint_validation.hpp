#pragma once
// Checks shared by every waypoint-based trajectory, so all of them reject bad input with the
// same wording: which waypoint, which coordinate, which value, what was expected.
#include "wbtune/common/text.hpp"

#include <Eigen/Core>

#include <string>

namespace wbtune::trajectory {


// At least 2 times, all finite, strictly increasing; throws wbtune::Error otherwise.
void validate_waypoint_times(const Eigen::VectorXd& times);

}  // namespace wbtune::trajectory
