#pragma once
// Checks shared by every waypoint-based trajectory, so all of them reject bad input with the
// same wording: which waypoint, which coordinate, which value, what was expected.
#include <Eigen/Core>

#include <string>

namespace wbtune::trajectory {

// Full-precision text of a number for error messages ("nan", "inf" included).
std::string number_text(double value);

// At least 2 times, all finite, strictly increasing; throws wbtune::Error otherwise.
void validate_waypoint_times(const Eigen::VectorXd& times);

}  // namespace wbtune::trajectory
