#include "wbtune/trajectory/orientation_trajectory.hpp"

#include "../common/expect_error.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using wbtune::trajectory::OrientationTrajectory;
using wbtune::trajectory::rotation_exp;
using wbtune::trajectory::rotation_log;
using wbtune::trajectory::WaypointTrajectory;

namespace {

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

double angular_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return rotation_log(a.conjugate() * b).norm();
}

// Four waypoints with small (series branch, < 0.1 rad) and large relative rotations about
// changing axes, starting away from the identity.
OrientationTrajectory tumbling_trajectory() {
  Eigen::VectorXd times(4);
  times << 0.0, 1.0, 1.7, 3.5;
  const Eigen::Quaterniond q0 = about({0.3, -1.0, 0.2}, 0.8);
  return OrientationTrajectory(times, {q0, q0 * about({1, 0, 0}, 0.05), q0 * about({0.2, 1.0, -0.5}, 1.4),
                                       q0 * about({-0.4, 0.3, 1.0}, 2.6)});
}

// World angular velocity from orientations: q(t + h) ~= Exp(omega 2h) q(t - h).
Eigen::Vector3d finite_difference_angular_velocity(const OrientationTrajectory& trajectory, double t, double h) {
  const Eigen::Quaterniond later = trajectory.sample(t + h).orientation;
  const Eigen::Quaterniond earlier = trajectory.sample(t - h).orientation;
  return rotation_log(later * earlier.conjugate()) / (2 * h);
}

}  // namespace

TEST(RotationExpLog, AreInverseAndMatchAngleAxis) {
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e-9, -2e-9, 0),
                                  Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(-2.0, 1.0, 1.5)}) {
    const Eigen::Quaterniond q = rotation_exp(r);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((rotation_log(q) - r).norm(), 1e-12);
    if (r.norm() > 0) {
      EXPECT_LT(angular_distance(q, Eigen::Quaterniond(Eigen::AngleAxisd(r.norm(), r.normalized()))), 1e-12);
    }
    // -q is the same rotation: the log takes the short way.
    EXPECT_LT((rotation_log(Eigen::Quaterniond(-q.coeffs())) - r).norm(), 1e-12);
  }
}

TEST(OrientationTrajectory, PassesThroughEveryWaypointWithUnitNorm) {
  const auto trajectory = tumbling_trajectory();
  for (int i = 0; i < trajectory.waypoint_count(); ++i) {
    const auto q = trajectory.sample(trajectory.times()(i)).orientation;
    EXPECT_LT(angular_distance(q, trajectory.orientations()[static_cast<std::size_t>(i)]), 1e-9) << "waypoint " << i;
  }
  for (double t = -1.0; t < 5.0; t += 0.013) {
    EXPECT_NEAR(trajectory.sample(t).orientation.norm(), 1.0, 1e-12) << "t = " << t;
  }
}

TEST(OrientationTrajectory, AngularVelocityAndAccelerationMatchFiniteDifferences) {
  const auto trajectory = tumbling_trajectory();
  const double h = 1e-5;
  for (double t = 0.01; t < 3.5; t += 0.0173) {
    const auto s = trajectory.sample(t);
    EXPECT_LT((s.angular_velocity - finite_difference_angular_velocity(trajectory, t, h)).norm(), 1e-7)
        << "t = " << t;
    const Eigen::Vector3d fd_acceleration =
        (trajectory.sample(t + h).angular_velocity - trajectory.sample(t - h).angular_velocity) / (2 * h);
    EXPECT_LT((s.angular_acceleration - fd_acceleration).norm(), 1e-5) << "t = " << t;
  }
}

TEST(OrientationTrajectory, AngularVelocityAndAccelerationContinuousAcrossWaypoints) {
  const auto trajectory = tumbling_trajectory();
  const double delta = 1e-7;
  for (int i = 1; i + 1 < trajectory.waypoint_count(); ++i) {
    const double t = trajectory.times()(i);
    const auto before = trajectory.sample(t - delta);
    const auto after = trajectory.sample(t + delta);
    EXPECT_LT((after.angular_velocity - before.angular_velocity).norm(), 1e-5);
    EXPECT_LT((after.angular_acceleration - before.angular_acceleration).norm(), 1e-4);
  }
}

TEST(OrientationTrajectory, StartsAndEndsAtRestAndHoldsTheEnds) {
  const auto trajectory = tumbling_trajectory();
  for (double t : {-2.0, 0.0, 3.5, 9.0}) {
    const auto s = trajectory.sample(t);
    EXPECT_LT(s.angular_velocity.norm(), 1e-12);
    EXPECT_LT(s.angular_acceleration.norm(), 1e-12);
  }
  EXPECT_LT(angular_distance(trajectory.sample(9.0).orientation, trajectory.orientations().back()), 1e-12);
  EXPECT_LT(angular_distance(trajectory.sample(-2.0).orientation, trajectory.orientations().front()), 1e-12);
}

TEST(OrientationTrajectory, SingleAxisReducesToTheScalarAngleSpline) {
  Eigen::VectorXd times(3);
  times << 0.0, 1.2, 2.0;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2).normalized();
  const Eigen::Quaterniond q0 = about({0, 0, 1}, 0.3);
  // Rotations about the world axis `axis` applied on top of q0.
  auto world_rotation = [&](double angle) { return about(axis, angle) * q0; };
  const OrientationTrajectory trajectory(times, {world_rotation(0.0), world_rotation(1.0), world_rotation(0.4)});
  Eigen::MatrixXd angles(3, 1);
  angles << 0.0, 1.0, 0.4;
  const WaypointTrajectory angle(times, angles);
  for (double t = 0.0; t <= 2.0; t += 0.05) {
    const auto expected = angle.sample(t);
    const auto s = trajectory.sample(t);
    EXPECT_LT(angular_distance(s.orientation, world_rotation(expected.position(0))), 1e-12);
    EXPECT_LT((s.angular_velocity - expected.velocity(0) * axis).norm(), 1e-12);
    EXPECT_LT((s.angular_acceleration - expected.acceleration(0) * axis).norm(), 1e-11);
  }
}

TEST(OrientationTrajectory, NegatedQuaternionIsTheSameWaypoint) {
  Eigen::VectorXd times(2);
  times << 0.0, 1.0;
  const Eigen::Quaterniond q1 = about({0, 1, 0}, 0.7);
  const OrientationTrajectory positive(times, {Eigen::Quaterniond::Identity(), q1});
  const OrientationTrajectory negative(times, {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(-q1.coeffs())});
  for (double t = 0.0; t <= 1.0; t += 0.1) {
    EXPECT_LT(angular_distance(positive.sample(t).orientation, negative.sample(t).orientation), 1e-12);
  }
}

TEST(OrientationTrajectoryBadInput, NonUnitQuaternion) {
  Eigen::VectorXd times(2);
  times << 0.0, 1.0;
  expect_error_mentioning(
      [&] { OrientationTrajectory(times, {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(1.1, 0, 0, 0)}); },
      {"waypoint 1", "w 1.1", "norm 1.1", "unit quaternion"});
}

TEST(OrientationTrajectoryBadInput, NaNQuaternion) {
  Eigen::VectorXd times(2);
  times << 0.0, 1.0;
  expect_error_mentioning(
      [&] { OrientationTrajectory(times, {Eigen::Quaterniond(std::nan(""), 0, 0, 0), Eigen::Quaterniond::Identity()}); },
      {"waypoint 0", "non-finite"});
}

TEST(OrientationTrajectoryBadInput, TimesAndOrientationsCountsDiffer) {
  Eigen::VectorXd times(3);
  times << 0.0, 1.0, 2.0;
  expect_error_mentioning(
      [&] { OrientationTrajectory(times, {Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()}); },
      {"3 waypoint times", "2 orientations"});
}

TEST(OrientationTrajectoryBadInput, NonIncreasingTimes) {
  Eigen::VectorXd times(2);
  times << 1.0, 1.0;
  expect_error_mentioning(
      [&] { OrientationTrajectory(times, {Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()}); },
      {"waypoint 1 time 1 s", "strictly increasing"});
}

TEST(OrientationTrajectoryBadInput, HalfTurnFromTheFirstWaypoint) {
  Eigen::VectorXd times(2);
  times << 0.0, 1.0;
  expect_error_mentioning(
      [&] { OrientationTrajectory(times, {Eigen::Quaterniond::Identity(), about({0, 0, 1}, std::numbers::pi)}); },
      {"waypoint 1", "rotated 3.14159", "less than pi"});
}
