#pragma once
// Waypoint times when the user gives none: each segment lasts its straight-line length
// divided by a maximum speed, as in the authors' generator (0.1 m/s by default; 0.05 m/s in
// the heavy-weight scenario). For joint waypoints the same rule applies in rad and rad/s.
#include <Eigen/Core>

namespace wbtune::trajectory {

inline constexpr double kDefaultMaxSpeed = 0.1;  // m/s, the authors' default

// points: one row per waypoint (at least 2, finite). Returns times starting at start_time,
// t_i = t_{i-1} + |p_i - p_{i-1}| / max_speed. Throws wbtune::Error for max_speed <= 0 or not
// finite, and for two consecutive identical waypoints (the segment would take no time).
Eigen::VectorXd times_from_max_speed(const Eigen::MatrixXd& points, double max_speed = kDefaultMaxSpeed,
                                     double start_time = 0.0);

}  // namespace wbtune::trajectory
