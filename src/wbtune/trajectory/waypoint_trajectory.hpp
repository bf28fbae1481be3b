#pragma once
// A timed waypoint trajectory in any number of coordinates (Cartesian x-y-z or a subset of
// them, joint angles, rotation vectors): position, velocity and acceleration at any time.
//
// Interpolant: the piecewise-quintic spline through all waypoints that is C4 at interior
// waypoints and has zero velocity AND zero acceleration at the first and last waypoint.
// Why this one:
//  * the task needs C2 references with the robot at rest at both ends; a cubic spline can
//    zero the end velocity or the end acceleration but not both, a quintic can;
//  * among all interpolants with these end conditions it minimises the integrated squared
//    jerk (the quintic spline is the "minimum-jerk spline"), which keeps it smooth with few
//    oscillations, in the spirit of the paper's GP-mean generator ("tantamount to basis
//    splines", ref. [20]);
//  * with two waypoints it is the classic minimum-jerk profile
//    p0 + (p1 - p0)(10 s^3 - 15 s^4 + 6 s^5), s = (t - t0) / (t1 - t0), so the obstacle case
//    (z: 0 -> 0.25 m in 2.5 s) passes z = 0.125 m at t = 1.25 s (the paper's 0.12 m is that
//    value rounded, or its GP generator's slightly different mean);
//  * it is unique, so inserting a waypoint at a time t' valued at the spline at t' leaves
//    the trajectory unchanged (the old spline already satisfies every new condition).
// The unknowns are the velocity and acceleration at interior waypoints (each segment is the
// quintic Hermite polynomial of its end positions, velocities and accelerations, so C2 holds
// by construction); continuity of jerk and snap at interior waypoints gives a block-
// tridiagonal linear system of size 2 (n - 2), solved once (dense LU: waypoint counts are
// small) for all coordinates together.
//
// Before the first waypoint time the trajectory holds the first waypoint, after the last
// time it holds the last one (velocity and acceleration zero), matching the ends exactly.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace wbtune::trajectory {

// Reference at one instant: each vector has one entry per coordinate.
struct TrajectorySample {
  Eigen::VectorXd position;
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
};

class WaypointTrajectory {
 public:
  // times: one per waypoint, strictly increasing, finite. points: one ROW per waypoint (so
  // the paper's Lambda transposed), one column per coordinate; at least 2 rows, 1 column,
  // all finite. coordinate_names (optional, one per column, e.g. {"x","y","z"}) appear in
  // error messages and optimisation-variable names; default "c0", "c1", ...
  // Waypoint indices are 0-based everywhere. Throws wbtune::Error on bad input.
  WaypointTrajectory(Eigen::VectorXd times, Eigen::MatrixXd points,
                     std::vector<std::string> coordinate_names = {});

  int waypoint_count() const { return static_cast<int>(times_.size()); }
  int dimension() const { return static_cast<int>(points_.cols()); }
  const Eigen::VectorXd& times() const { return times_; }
  const Eigen::MatrixXd& points() const { return points_; }
  const std::vector<std::string>& coordinate_names() const { return coordinate_names_; }
  double start_time() const { return times_(0); }
  double end_time() const { return times_(times_.size() - 1); }

  // Any finite t is valid (outside [start, end] the end waypoints are held).
  TrajectorySample sample(double t) const;
  Eigen::VectorXd position(double t) const;

 private:
  void evaluate(double t, int derivatives, TrajectorySample& out) const;

  Eigen::VectorXd times_;
  Eigen::MatrixXd points_;
  std::vector<std::string> coordinate_names_;
  // Segment k covers [times_(k), times_(k+1)]; its polynomial in tau = t - times_(k) is
  // sum_j coefficients_[k](j, c) tau^j for coordinate c (6 rows, degree 5).
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> coefficients_;
};

}  // namespace wbtune::trajectory
