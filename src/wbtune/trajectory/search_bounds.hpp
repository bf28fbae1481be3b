#pragma once
// A hyperrectangle of admissible omega values, in real units (metres, radians, seconds).
#include <Eigen/Core>

namespace wbtune::trajectory {

struct SearchBounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
};

}  // namespace wbtune::trajectory
