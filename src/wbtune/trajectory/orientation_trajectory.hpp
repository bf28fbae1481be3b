#pragma once
// A timed orientation trajectory through unit-quaternion waypoints.
//
// Construction: every waypoint is expressed relative to the first one as a rotation vector
// r_i = Log(q_0^-1 q_i) (angle <= 180 deg, shortest way), the rotation vectors are
// interpolated by the same minimum-jerk quintic spline as positions (WaypointTrajectory), and
//   q(t) = q_0 Exp(r(t)).
// Why: Exp is smooth, so q(t) inherits the spline's C2 continuity (angular velocity and
// acceleration continuous), passes through every waypoint exactly, and starts and ends at
// rest; for a single axis of rotation it reduces to the scalar spline of the angle.
// Limitation: each waypoint must lie less than 180 deg (minus 1e-6 rad) from the first,
// where the logarithm is ambiguous; hand-orientation tasks stay far inside this.
//
// Outputs are in world axes, with q mapping the task frame to the world:
//   omega = R_0 J_l(r) r',   alpha = R_0 (d/dt[J_l(r)] r' + J_l(r) r''),
// where J_l is the left Jacobian of SO(3).
#include "wbtune/trajectory/waypoint_trajectory.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace wbtune::trajectory {

struct OrientationSample {
  Eigen::Quaterniond orientation;
  Eigen::Vector3d angular_velocity;      // world axes, rad/s
  Eigen::Vector3d angular_acceleration;  // world axes, rad/s^2
};

class OrientationTrajectory {
 public:
  // One time per waypoint (strictly increasing, finite, at least 2). Each quaternion must
  // have unit norm within 1e-6 (it is then normalised exactly) and finite entries; q and -q
  // are the same waypoint. Throws wbtune::Error naming the waypoint otherwise.
  OrientationTrajectory(Eigen::VectorXd times, std::vector<Eigen::Quaterniond> orientations);

  int waypoint_count() const { return static_cast<int>(orientations_.size()); }
  const Eigen::VectorXd& times() const { return rotation_vectors_.times(); }
  const std::vector<Eigen::Quaterniond>& orientations() const { return orientations_; }
  double start_time() const { return rotation_vectors_.start_time(); }
  double end_time() const { return rotation_vectors_.end_time(); }

  OrientationSample sample(double t) const;

 private:
  std::vector<Eigen::Quaterniond> orientations_;
  WaypointTrajectory rotation_vectors_;  // r(t), relative to orientations_[0]
};

// SO(3) helpers, exposed for the tests and for orientation task errors.
// Exp: rotation vector -> unit quaternion. Log: unit quaternion -> rotation vector with
// angle in [0, pi] (the shorter of q and -q).
Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& rotation_vector);
Eigen::Vector3d rotation_log(const Eigen::Quaterniond& q);

}  // namespace wbtune::trajectory
