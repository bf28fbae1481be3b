#include "wbtune/trajectory/orientation_trajectory.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/trajectory/waypoint_validation.hpp"

#include <cmath>
#include <numbers>

namespace wbtune::trajectory {
namespace {

constexpr double kUnitNormTolerance = 1e-6;
constexpr double kMaxAngleMargin = 1e-6;  // rad below pi
constexpr double kSeriesThreshold = 0.1;  // rad; below it the Taylor series are more accurate

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

std::vector<Eigen::Quaterniond> validated_unit(std::vector<Eigen::Quaterniond> orientations) {
  for (std::size_t i = 0; i < orientations.size(); ++i) {
    const auto& c = orientations[i].coeffs();
    if (!c.allFinite()) {
      throw Error("orientation trajectory: waypoint " + std::to_string(i) + " quaternion (w " +
                  number_text(orientations[i].w()) + ", x " + number_text(orientations[i].x()) + ", y " +
                  number_text(orientations[i].y()) + ", z " + number_text(orientations[i].z()) +
                  ") has a non-finite entry");
    }
    const double norm = c.norm();
    if (std::abs(norm - 1.0) > kUnitNormTolerance) {
      throw Error("orientation trajectory: waypoint " + std::to_string(i) + " quaternion (w " +
                  number_text(orientations[i].w()) + ", x " + number_text(orientations[i].x()) + ", y " +
                  number_text(orientations[i].y()) + ", z " + number_text(orientations[i].z()) + ") has norm " +
                  number_text(norm) + ", expected a unit quaternion (norm 1 within 1e-6)");
    }
    orientations[i].normalize();
  }
  return orientations;
}

WaypointTrajectory relative_rotation_vectors(const Eigen::VectorXd& times,
                                             const std::vector<Eigen::Quaterniond>& orientations) {
  validate_waypoint_times(times);
  if (static_cast<Eigen::Index>(orientations.size()) != times.size()) {
    throw Error("orientation trajectory: " + std::to_string(times.size()) + " waypoint times but " +
                std::to_string(orientations.size()) + " orientations; expected one time per orientation");
  }
  Eigen::MatrixXd points(times.size(), 3);
  const Eigen::Quaterniond first_inverse = orientations.front().conjugate();
  for (std::size_t i = 0; i < orientations.size(); ++i) {
    const Eigen::Vector3d r = rotation_log(first_inverse * orientations[i]);
    if (r.norm() > std::numbers::pi - kMaxAngleMargin) {
      throw Error("orientation trajectory: waypoint " + std::to_string(i) + " is rotated " +
                  number_text(r.norm()) +
                  " rad from waypoint 0; expected less than pi (180 deg) so the interpolation is unambiguous");
    }
    points.row(static_cast<Eigen::Index>(i)) = r.transpose();
  }
  return WaypointTrajectory(times, points, {"rx", "ry", "rz"});
}

}  // namespace

Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  const double half = 0.5 * angle;
  // sin(half)/angle, by its series near 0 to avoid 0/0.
  const double scale = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
  Eigen::Quaterniond q;
  q.w() = std::cos(half);
  q.vec() = scale * rotation_vector;
  return q;
}

Eigen::Vector3d rotation_log(const Eigen::Quaterniond& q) {
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Eigen::Vector3d v = sign * q.vec();
  const double n = v.norm();
  if (n == 0.0) return Eigen::Vector3d::Zero();
  const double angle = 2.0 * std::atan2(n, w);
  return (angle / n) * v;
}

OrientationTrajectory::OrientationTrajectory(Eigen::VectorXd times, std::vector<Eigen::Quaterniond> orientations)
    : orientations_(validated_unit(std::move(orientations))),
      rotation_vectors_(relative_rotation_vectors(times, orientations_)) {}

OrientationSample OrientationTrajectory::sample(double t) const {
  const TrajectorySample s = rotation_vectors_.sample(t);
  const Eigen::Vector3d r = s.position;
  const Eigen::Vector3d dr = s.velocity;
  const Eigen::Vector3d ddr = s.acceleration;

  // J_l(r) = I + a [r]x + b [r]x^2 with a = (1 - cos th)/th^2, b = (th - sin th)/th^3, and the
  // derivatives da/dt = (a'/th)(r.r'), db/dt = (b'/th)(r.r').
  const double th = r.norm();
  const double th2 = th * th;
  double a, b, da_over_th, db_over_th;
  if (th < kSeriesThreshold) {
    a = 0.5 - th2 / 24.0 + th2 * th2 / 720.0 - th2 * th2 * th2 / 40320.0;
    b = 1.0 / 6.0 - th2 / 120.0 + th2 * th2 / 5040.0 - th2 * th2 * th2 / 362880.0;
    da_over_th = -1.0 / 12.0 + th2 / 180.0 - th2 * th2 / 6720.0;
    db_over_th = -1.0 / 60.0 + th2 / 1260.0 - th2 * th2 / 60480.0;
  } else {
    const double s_th = std::sin(th), c_th = std::cos(th);
    a = (1.0 - c_th) / th2;
    b = (th - s_th) / (th2 * th);
    da_over_th = (th * s_th - 2.0 * (1.0 - c_th)) / (th2 * th2);
    db_over_th = (th * (1.0 - c_th) - 3.0 * (th - s_th)) / (th2 * th2 * th);
  }
  const Eigen::Matrix3d R = skew(r);
  const Eigen::Matrix3d dR = skew(dr);
  const Eigen::Matrix3d J = Eigen::Matrix3d::Identity() + a * R + b * R * R;
  const double r_dot_dr = r.dot(dr);
  const Eigen::Matrix3d dJ =
      (da_over_th * r_dot_dr) * R + a * dR + (db_over_th * r_dot_dr) * R * R + b * (dR * R + R * dR);

  const Eigen::Quaterniond& q0 = orientations_.front();
  const Eigen::Matrix3d R0 = q0.toRotationMatrix();
  OrientationSample out;
  out.orientation = (q0 * rotation_exp(r)).normalized();
  out.angular_velocity = R0 * (J * dr);
  out.angular_acceleration = R0 * (dJ * dr + J * ddr);
  return out;
}

}  // namespace wbtune::trajectory
