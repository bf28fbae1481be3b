#include "wbtune/trajectory/waypoint_timing.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/trajectory/waypoint_validation.hpp"

#include <cmath>

namespace wbtune::trajectory {

Eigen::VectorXd times_from_max_speed(const Eigen::MatrixXd& points, double max_speed, double start_time) {
  if (!std::isfinite(max_speed) || !(max_speed > 0.0)) {
    throw Error("trajectory: maximum speed is " + number_text(max_speed) + ", expected a finite value > 0");
  }
  if (!std::isfinite(start_time)) {
    throw Error("trajectory: start time is " + number_text(start_time) + ", expected a finite number");
  }
  if (points.rows() < 2) {
    throw Error("trajectory: needs at least 2 waypoints (start and goal), got " + std::to_string(points.rows()));
  }
  if (!points.allFinite()) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      for (Eigen::Index c = 0; c < points.cols(); ++c) {
        if (!std::isfinite(points(i, c))) {
          throw Error("trajectory: waypoint " + std::to_string(i) + " coordinate " + std::to_string(c) + " is " +
                      number_text(points(i, c)) + ", expected a finite number");
        }
      }
    }
  }
  Eigen::VectorXd times(points.rows());
  times(0) = start_time;
  for (Eigen::Index i = 1; i < points.rows(); ++i) {
    const double distance = (points.row(i) - points.row(i - 1)).norm();
    if (!(distance > 0.0)) {
      throw Error("trajectory: waypoints " + std::to_string(i - 1) + " and " + std::to_string(i) +
                  " are identical, so no time can be derived from the maximum speed; give the times explicitly");
    }
    times(i) = times(i - 1) + distance / max_speed;
  }
  return times;
}

}  // namespace wbtune::trajectory
