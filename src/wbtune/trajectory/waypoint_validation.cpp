#include "wbtune/trajectory/waypoint_validation.hpp"

#include "wbtune/common/error.hpp"

#include <cmath>
#include <sstream>

namespace wbtune::trajectory {

void validate_waypoint_times(const Eigen::VectorXd& times) {
  if (times.size() < 2) {
    throw Error("trajectory: needs at least 2 waypoints (start and goal), got " +
                std::to_string(times.size()));
  }
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times(i))) {
      throw Error("trajectory: waypoint " + std::to_string(i) + " time is " + number_text(times(i)) +
                  ", expected a finite number of seconds");
    }
    if (i > 0 && !(times(i) > times(i - 1))) {
      throw Error("trajectory: waypoint " + std::to_string(i) + " time " + number_text(times(i)) +
                  " s is not after waypoint " + std::to_string(i - 1) + " time " +
                  number_text(times(i - 1)) + " s; waypoint times must be strictly increasing");
    }
  }
}

}  // namespace wbtune::trajectory
