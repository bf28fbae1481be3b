#include "wbtune/trajectory/waypoint_trajectory.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/trajectory/waypoint_validation.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>

namespace wbtune::trajectory {
namespace {

// Coefficients c0..c5 of the quintic on [0, h] with the given end position, velocity and
// acceleration (quintic Hermite interpolation).
std::array<double, 6> quintic_hermite(double p0, double v0, double a0, double p1, double v1,
                                      double a1, double h) {
  // Residuals left for c3 t^3 + c4 t^4 + c5 t^5 at t = h, in position, velocity, acceleration.
  const double P = p1 - p0 - v0 * h - 0.5 * a0 * h * h;
  const double V = v1 - v0 - a0 * h;
  const double A = a1 - a0;
  const double h2 = h * h, h3 = h2 * h;
  return {p0,
          v0,
          0.5 * a0,
          (20.0 * P - 8.0 * V * h + A * h2) / (2.0 * h3),
          (-15.0 * P + 7.0 * V * h - A * h2) / (h3 * h),
          (12.0 * P - 6.0 * V * h + A * h2) / (2.0 * h3 * h2)};
}

// Linear map from (p0, v0, a0, p1, v1, a1) to (jerk at 0, snap at 0, jerk at h, snap at h)
// of that quintic; obtained column by column from unit inputs (the map is exactly linear).
Eigen::Matrix<double, 4, 6> jerk_snap_map(double h) {
  Eigen::Matrix<double, 4, 6> map;
  for (int k = 0; k < 6; ++k) {
    std::array<double, 6> unit{};
    unit[static_cast<std::size_t>(k)] = 1.0;
    const auto c = quintic_hermite(unit[0], unit[1], unit[2], unit[3], unit[4], unit[5], h);
    map(0, k) = 6.0 * c[3];
    map(1, k) = 24.0 * c[4];
    map(2, k) = 6.0 * c[3] + 24.0 * c[4] * h + 60.0 * c[5] * h * h;
    map(3, k) = 24.0 * c[4] + 120.0 * c[5] * h;
  }
  return map;
}

void validate_points(const Eigen::VectorXd& times, const Eigen::MatrixXd& points,
                     const std::vector<std::string>& names) {
  if (points.rows() != times.size()) {
    throw Error("trajectory: " + std::to_string(times.size()) + " waypoint times but " +
                std::to_string(points.rows()) + " waypoints (rows); expected one time per waypoint");
  }
  if (points.cols() < 1) throw Error("trajectory: waypoints have no coordinates (0 columns)");
  if (!names.empty() && static_cast<Eigen::Index>(names.size()) != points.cols()) {
    throw Error("trajectory: " + std::to_string(names.size()) + " coordinate names for " +
                std::to_string(points.cols()) + " coordinates; expected one name per coordinate");
  }
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    for (Eigen::Index c = 0; c < points.cols(); ++c) {
      if (!std::isfinite(points(i, c))) {
        throw Error("trajectory: waypoint " + std::to_string(i) + " coordinate " +
                    names[static_cast<std::size_t>(c)] + " is " + number_text(points(i, c)) +
                    ", expected a finite number");
      }
    }
  }
}

// "c0", "c1", ... for a trajectory given no coordinate names.
std::vector<std::string> default_coordinate_names(Eigen::Index columns) {
  std::vector<std::string> names;
  for (Eigen::Index c = 0; c < columns; ++c) {
    std::string name = "c";  // appended, not "c" + ..., which trips GCC 12's -Wrestrict false positive
    name += std::to_string(c);
    names.push_back(std::move(name));
  }
  return names;
}

// Velocities and accelerations at every waypoint (one row each); the end ones stay zero.
struct WaypointDerivatives {
  Eigen::MatrixXd velocity;
  Eigen::MatrixXd acceleration;
};

// Solves for the interior waypoints' velocities and accelerations that make jerk and snap
// continuous there (see the header).
WaypointDerivatives waypoint_derivatives(const Eigen::VectorXd& times, const Eigen::MatrixXd& points) {
  const int n = static_cast<int>(times.size());
  const int d = static_cast<int>(points.cols());
  WaypointDerivatives result{Eigen::MatrixXd::Zero(n, d), Eigen::MatrixXd::Zero(n, d)};

  const int interior = n - 2;
  if (interior > 0) {
    std::vector<Eigen::Matrix<double, 4, 6>> maps;
    for (int k = 0; k + 1 < n; ++k) maps.push_back(jerk_snap_map(times(k + 1) - times(k)));
    // Unknowns: v_j at 2 (j - 1), a_j at 2 (j - 1) + 1 for interior waypoints j = 1..n-2.
    Eigen::MatrixXd system = Eigen::MatrixXd::Zero(2 * interior, 2 * interior);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(2 * interior, d);
    for (int i = 1; i <= interior; ++i) {
      const auto& left = maps[static_cast<std::size_t>(i - 1)];   // segment ending at waypoint i
      const auto& right = maps[static_cast<std::size_t>(i)];      // segment starting at waypoint i
      for (int derivative = 0; derivative < 2; ++derivative) {     // 0: jerk, 1: snap
        const int row = 2 * (i - 1) + derivative;
        // Row: (value at the end of the left segment) - (value at the start of the right one) = 0.
        // slot 0/1/2 = position/velocity/acceleration of `waypoint`; positions are known (rhs),
        // end velocities and accelerations are zero, the rest are unknowns.
        auto add = [&](int waypoint, int slot, double factor) {
          if (slot == 0) {
            rhs.row(row) -= factor * points.row(waypoint);
          } else if (waypoint >= 1 && waypoint <= interior) {
            system(row, 2 * (waypoint - 1) + (slot - 1)) += factor;
          }
        };
        for (int slot = 0; slot < 3; ++slot) {
          add(i - 1, slot, left(2 + derivative, slot));
          add(i, slot, left(2 + derivative, 3 + slot) - right(derivative, slot));
          add(i + 1, slot, -right(derivative, 3 + slot));
        }
      }
    }
    const Eigen::MatrixXd solution = system.partialPivLu().solve(rhs);
    for (int j = 1; j <= interior; ++j) {
      result.velocity.row(j) = solution.row(2 * (j - 1));
      result.acceleration.row(j) = solution.row(2 * (j - 1) + 1);
    }
  }
  return result;
}

// Each segment's quintic Hermite polynomial (rows: powers of tau, columns: coordinates).
std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> segment_coefficients(const Eigen::VectorXd& times,
                                                                           const Eigen::MatrixXd& points,
                                                                           const WaypointDerivatives& at) {
  const int n = static_cast<int>(times.size());
  const int d = static_cast<int>(points.cols());
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> coefficients;
  coefficients.reserve(static_cast<std::size_t>(n - 1));
  for (int k = 0; k + 1 < n; ++k) {
    const double h = times(k + 1) - times(k);
    Eigen::Matrix<double, 6, Eigen::Dynamic> segment(6, d);
    for (int c = 0; c < d; ++c) {
      const auto coeffs = quintic_hermite(points(k, c), at.velocity(k, c), at.acceleration(k, c),
                                          points(k + 1, c), at.velocity(k + 1, c), at.acceleration(k + 1, c), h);
      for (int j = 0; j < 6; ++j) segment(j, c) = coeffs[static_cast<std::size_t>(j)];
    }
    coefficients.push_back(std::move(segment));
  }
  return coefficients;
}

}  // namespace

WaypointTrajectory::WaypointTrajectory(Eigen::VectorXd times, Eigen::MatrixXd points,
                                       std::vector<std::string> coordinate_names)
    : times_(std::move(times)), points_(std::move(points)), coordinate_names_(std::move(coordinate_names)) {
  validate_waypoint_times(times_);
  if (coordinate_names_.empty()) coordinate_names_ = default_coordinate_names(points_.cols());
  validate_points(times_, points_, coordinate_names_);
  coefficients_ = segment_coefficients(times_, points_, waypoint_derivatives(times_, points_));
}

void WaypointTrajectory::evaluate(double t, int derivatives, TrajectorySample& out) const {
  if (!std::isfinite(t)) throw Error("trajectory: evaluation time is " + number_text(t) + ", expected a finite time");
  const int d = dimension();
  out.position.resize(d);
  if (derivatives > 0) {
    out.velocity = Eigen::VectorXd::Zero(d);
    out.acceleration = Eigen::VectorXd::Zero(d);
  }
  // Hold the ends (zero velocity and acceleration there make this C2 with the spline).
  if (t <= start_time()) {
    out.position = points_.row(0).transpose();
    return;
  }
  if (t >= end_time()) {
    out.position = points_.row(points_.rows() - 1).transpose();
    return;
  }
  const auto* upper = std::upper_bound(times_.data(), times_.data() + times_.size(), t);
  const auto segment_index = static_cast<std::size_t>(upper - times_.data() - 1);
  const auto& c = coefficients_[segment_index];
  const double tau = t - times_(static_cast<Eigen::Index>(segment_index));
  // Horner's rule for the position and its first two derivatives.
  out.position = c.row(5).transpose();
  for (int j = 4; j >= 0; --j) out.position = out.position * tau + c.row(j).transpose();
  if (derivatives > 0) {
    out.velocity = 5.0 * c.row(5).transpose();
    for (int j = 4; j >= 1; --j) out.velocity = out.velocity * tau + j * c.row(j).transpose();
    out.acceleration = 20.0 * c.row(5).transpose();
    for (int j = 4; j >= 2; --j) out.acceleration = out.acceleration * tau + (j * (j - 1)) * c.row(j).transpose();
  }
}

TrajectorySample WaypointTrajectory::sample(double t) const {
  TrajectorySample out;
  evaluate(t, 2, out);
  return out;
}

Eigen::VectorXd WaypointTrajectory::position(double t) const {
  TrajectorySample out;
  evaluate(t, 0, out);
  return out.position;
}

}  // namespace wbtune::trajectory
