#pragma once
// A waypoint trajectory whose chosen waypoint coordinates and times form the optimisation
// vector omega (paper Sec. III-C):
//  * insert_waypoint(t')        eq. 16: add an "optimisation" waypoint valued at the
//                               trajectory at t' (the trajectory itself does not change);
//  * select(waypoint, coords, time)  eq. 15: which coordinates (and the time) of a waypoint
//                               enter omega, appended in call order;
//  * omega() / set_omega(w)     read or replace those values; setting rebuilds the spline;
//  * min_max_bounds / box_bounds   eq. 17 or omega +- delta; set_bounds makes set_omega
//                               reject values outside them;
//  * grid_resolution            per variable kind (Cartesian 0.03 m, time t_n / n_g).
// Everything is in real units; normalising to [0, 1] is the optimiser's business.
#include "wbtune/trajectory/optimization_variable.hpp"
#include "wbtune/trajectory/search_bounds.hpp"
#include "wbtune/trajectory/waypoint_trajectory.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wbtune::trajectory {

// Eq. 17 takes each variable's interval from the min and max over the waypoints of that
// coordinate (or over the waypoint times for a time variable). The margins shrink the time
// interval: the paper's text is [t_1, t_n] (margins 0; note that t' at exactly t_1 or t_n
// would then collide with an end waypoint and set_omega rejects it), the authors' obstacle
// code used t' in [0.25, 2.4] s, i.e. margins 0.25 and 0.1 for [0, 2.5].
struct MinMaxBoundsOptions {
  double time_margin_start = 0.0;  // s added to the earliest waypoint time
  double time_margin_end = 0.0;    // s removed from the latest waypoint time
};

// Grid step per variable kind (paper Sec. III-C). The joint step is this project's choice
// (the paper only used Cartesian and time variables).
struct GridResolution {
  double position = 0.03;  // m: "our robot is no more accurate than 2 cm so we use a 3 cm grid"
  double joint = 0.05;     // rad
  int time_steps = 20;     // n_g: the time step is t_n / n_g
};

class OptimizableTrajectory {
 public:
  explicit OptimizableTrajectory(WaypointTrajectory trajectory,
                                 CoordinateKind kind = CoordinateKind::CartesianPosition);

  const WaypointTrajectory& trajectory() const { return trajectory_; }
  CoordinateKind coordinate_kind() const { return kind_; }

  // Eq. 16. t' must lie strictly between two existing waypoint times. Returns the new
  // waypoint's index; variables already selected keep referring to their waypoints. Names of
  // inserted waypoints' variables use a prime: "z'", "t'" (second insertion: "z'2", "t'2").
  int insert_waypoint(double time);

  // Eq. 15. Appends the named coordinates of a waypoint (in the given order) and, if
  // include_time, its time. Variables of original waypoint i are named "<coord>_i", "t_i".
  void select(int waypoint, const std::vector<std::string>& coordinates, bool include_time);

  const std::vector<OptimizationVariable>& variables() const { return variables_; }
  int size() const { return static_cast<int>(variables_.size()); }

  Eigen::VectorXd omega() const;
  // Replaces the selected values and rebuilds the trajectory. Throws wbtune::Error (and
  // changes nothing) when omega has the wrong size, a non-finite entry, an entry outside the
  // bounds set with set_bounds (tolerance 1e-9 of the interval width, so grid end points
  // computed in floating point are accepted), or makes waypoint times non-increasing.
  void set_omega(const Eigen::VectorXd& omega);
  void set_omega(const std::vector<double>& omega);

  // Eq. 17 from the CURRENT waypoints (call it on the default trajectory, before
  // optimising). Throws if an interval would be empty.
  SearchBounds min_max_bounds(const MinMaxBoundsOptions& options = {}) const;
  // omega +- half_widths (all > 0), e.g. the heavy-weight scenario's [0.05, 0.05, 0.02, 1.0]
  // for [x, y, z, t] (the paper prints it in the order [t, x, y, z]).
  SearchBounds box_bounds(const Eigen::VectorXd& half_widths) const;
  // Bounds that set_omega enforces from now on; the current omega must lie inside them.
  // Until called, omega is unbounded.
  void set_bounds(SearchBounds bounds);
  const SearchBounds& bounds() const { return bounds_; }

  // One step per variable, in its own unit.
  Eigen::VectorXd grid_resolution(const GridResolution& resolution = {}) const;

 private:
  void check_omega(const Eigen::VectorXd& omega, const char* what) const;

  WaypointTrajectory trajectory_;
  CoordinateKind kind_;
  std::vector<std::string> waypoint_labels_;  // name suffix per waypoint: "_0", "'", ...
  int insertions_ = 0;
  std::vector<OptimizationVariable> variables_;
  SearchBounds bounds_;
};

}  // namespace wbtune::trajectory
