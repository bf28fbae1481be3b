#include "wbtune/trajectory/waypoint_timing.hpp"
#include "wbtune/trajectory/waypoint_trajectory.hpp"

#include "../common/expect_error.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using wbtune::trajectory::times_from_max_speed;
using wbtune::trajectory::WaypointTrajectory;

namespace {

// Five 3-D waypoints with very unequal segment durations (0.3 s to 3 s).
WaypointTrajectory uneven_trajectory() {
  Eigen::VectorXd times(5);
  times << 0.5, 0.8, 2.0, 5.0, 5.6;
  Eigen::MatrixXd points(5, 3);
  points << -0.35, 0.20, 0.00,  //
      -0.30, 0.25, 0.10,        //
      -0.20, 0.22, 0.05,        //
      -0.25, 0.10, 0.30,        //
      -0.10, 0.15, 0.25;
  return WaypointTrajectory(times, points, {"x", "y", "z"});
}

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

}  // namespace

TEST(WaypointTrajectory, PassesThroughEveryWaypointAtItsTime) {
  const auto trajectory = uneven_trajectory();
  for (int i = 0; i < trajectory.waypoint_count(); ++i) {
    const Eigen::VectorXd p = trajectory.position(trajectory.times()(i));
    EXPECT_LT(max_abs(p - trajectory.points().row(i).transpose()), 1e-9) << "waypoint " << i;
  }
}

TEST(WaypointTrajectory, PositionVelocityAccelerationContinuousAcrossWaypoints) {
  const auto trajectory = uneven_trajectory();
  const double delta = 1e-7;
  for (int i = 1; i + 1 < trajectory.waypoint_count(); ++i) {
    const double t = trajectory.times()(i);
    const auto before = trajectory.sample(t - delta);
    const auto after = trajectory.sample(t + delta);
    // Across 2e-7 s a C2 spline's acceleration moves by about jerk * 2e-7; a kink would be O(1).
    EXPECT_LT(max_abs(after.position - before.position), 1e-6) << "waypoint " << i;
    EXPECT_LT(max_abs(after.velocity - before.velocity), 1e-5) << "waypoint " << i;
    EXPECT_LT(max_abs(after.acceleration - before.acceleration), 1e-4) << "waypoint " << i;
  }
}

TEST(WaypointTrajectory, VelocityAndAccelerationMatchFiniteDifferences) {
  const auto trajectory = uneven_trajectory();
  const double h = 1e-5;
  for (double t = 0.52; t < 5.59; t += 0.0731) {
    const auto s = trajectory.sample(t);
    const Eigen::VectorXd fd_velocity = (trajectory.position(t + h) - trajectory.position(t - h)) / (2 * h);
    const Eigen::VectorXd fd_acceleration =
        (trajectory.sample(t + h).velocity - trajectory.sample(t - h).velocity) / (2 * h);
    EXPECT_LT(max_abs(s.velocity - fd_velocity), 1e-6) << "t = " << t;
    EXPECT_LT(max_abs(s.acceleration - fd_acceleration), 1e-5) << "t = " << t;
  }
}

TEST(WaypointTrajectory, ZeroVelocityAndAccelerationAtBothEnds) {
  const auto trajectory = uneven_trajectory();
  for (double t : {trajectory.start_time(), trajectory.end_time()}) {
    const auto s = trajectory.sample(t);
    EXPECT_LT(max_abs(s.velocity), 1e-12);
    EXPECT_LT(max_abs(s.acceleration), 1e-12);
  }
  // Just inside the ends velocity ~ jerk t^2 / 2 and acceleration ~ jerk t: both vanish.
  const double eps = 1e-6;
  for (double t : {trajectory.start_time() + eps, trajectory.end_time() - eps}) {
    const auto s = trajectory.sample(t);
    EXPECT_LT(max_abs(s.velocity), 1e-9);
    EXPECT_LT(max_abs(s.acceleration), 1e-3);
  }
}

TEST(WaypointTrajectory, HoldsFirstWaypointBeforeAndLastWaypointAfter) {
  const auto trajectory = uneven_trajectory();
  for (double t : {-10.0, 0.0, 0.4999}) {
    const auto s = trajectory.sample(t);
    EXPECT_EQ(s.position, trajectory.points().row(0).transpose());
    EXPECT_EQ(max_abs(s.velocity), 0.0);
    EXPECT_EQ(max_abs(s.acceleration), 0.0);
  }
  for (double t : {5.6001, 7.0, 1e6}) {
    const auto s = trajectory.sample(t);
    EXPECT_EQ(s.position, trajectory.points().row(4).transpose());
    EXPECT_EQ(max_abs(s.velocity), 0.0);
    EXPECT_EQ(max_abs(s.acceleration), 0.0);
  }
}

TEST(WaypointTrajectory, TwoWaypointsGiveTheMinimumJerkProfile) {
  // Obstacle scenario: z from 0 to 0.25 m in 2.5 s.
  Eigen::VectorXd times(2);
  times << 0.0, 2.5;
  Eigen::MatrixXd points(2, 1);
  points << 0.0, 0.25;
  const WaypointTrajectory trajectory(times, points, {"z"});
  for (double t = 0.0; t <= 2.5; t += 0.05) {
    const double s = t / 2.5;
    const double z = 0.25 * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    const double dz = 0.25 / 2.5 * (30 * s * s - 60 * s * s * s + 30 * std::pow(s, 4));
    const double ddz = 0.25 / (2.5 * 2.5) * (60 * s - 180 * s * s + 120 * s * s * s);
    const auto sample = trajectory.sample(t);
    EXPECT_NEAR(sample.position(0), z, 1e-12);
    EXPECT_NEAR(sample.velocity(0), dz, 1e-12);
    EXPECT_NEAR(sample.acceleration(0), ddz, 1e-12);
  }
  // The paper's z' = xi(1.25 s) = 0.12 m: the symmetric profile gives exactly half way.
  EXPECT_NEAR(trajectory.position(1.25)(0), 0.125, 1e-15);
}

TEST(WaypointTrajectory, MatchesDirectSolveOfAllQuinticSplineConditions) {
  // Reference: unknowns are the 6 monomial coefficients of every segment; conditions are
  // interpolation, C1..C4 at interior waypoints and zero velocity/acceleration at the ends.
  const auto trajectory = uneven_trajectory();
  const int n = trajectory.waypoint_count();
  const int unknowns = 6 * (n - 1);
  auto derivative_row = [](double tau, int order) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(6);
    for (int j = order; j < 6; ++j) {
      double factor = 1.0;
      for (int m = 0; m < order; ++m) factor *= (j - m);
      row(j) = factor * std::pow(tau, j - order);
    }
    return row;
  };
  for (int c = 0; c < trajectory.dimension(); ++c) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(unknowns, unknowns);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(unknowns);
    int row = 0;
    for (int k = 0; k + 1 < n; ++k) {
      const double h = trajectory.times()(k + 1) - trajectory.times()(k);
      A.block(row, 6 * k, 1, 6) = derivative_row(0.0, 0);
      b(row++) = trajectory.points()(k, c);
      A.block(row, 6 * k, 1, 6) = derivative_row(h, 0);
      b(row++) = trajectory.points()(k + 1, c);
      if (k + 2 < n) {
        for (int order = 1; order <= 4; ++order) {
          A.block(row, 6 * k, 1, 6) = derivative_row(h, order);
          A.block(row, 6 * (k + 1), 1, 6) = -derivative_row(0.0, order);
          ++row;
        }
      }
    }
    const double last_h = trajectory.times()(n - 1) - trajectory.times()(n - 2);
    for (int order = 1; order <= 2; ++order) {
      A.block(row++, 0, 1, 6) = derivative_row(0.0, order);
      A.block(row++, 6 * (n - 2), 1, 6) = derivative_row(last_h, order);
    }
    ASSERT_EQ(row, unknowns);
    const Eigen::VectorXd coefficients = A.fullPivLu().solve(b);
    for (double t = 0.5; t <= 5.6; t += 0.0377) {
      int k = 0;
      while (k + 2 < n && t >= trajectory.times()(k + 1)) ++k;
      const double tau = t - trajectory.times()(k);
      const auto s = trajectory.sample(t);
      EXPECT_NEAR(s.position(c), derivative_row(tau, 0).dot(coefficients.segment(6 * k, 6)), 1e-9);
      EXPECT_NEAR(s.velocity(c), derivative_row(tau, 1).dot(coefficients.segment(6 * k, 6)), 1e-8);
      EXPECT_NEAR(s.acceleration(c), derivative_row(tau, 2).dot(coefficients.segment(6 * k, 6)), 1e-7);
    }
  }
}

TEST(WaypointTrajectory, DefaultCoordinateNamesAreNumbered) {
  const WaypointTrajectory trajectory(Eigen::Vector2d(0, 1), Eigen::MatrixXd::Zero(2, 2));
  EXPECT_EQ(trajectory.coordinate_names(), (std::vector<std::string>{"c0", "c1"}));
}

TEST(WaypointTrajectoryBadInput, FewerThanTwoWaypoints) {
  expect_error_mentioning([] { WaypointTrajectory(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 3)); },
                          {"at least 2 waypoints", "got 1"});
}

TEST(WaypointTrajectoryBadInput, TimesAndWaypointCountsDiffer) {
  expect_error_mentioning([] { WaypointTrajectory(Eigen::Vector3d(0, 1, 2), Eigen::MatrixXd::Zero(2, 3)); },
                          {"3 waypoint times", "2 waypoints"});
}

TEST(WaypointTrajectoryBadInput, CoordinateNamesCountDiffers) {
  expect_error_mentioning(
      [] { WaypointTrajectory(Eigen::Vector2d(0, 1), Eigen::MatrixXd::Zero(2, 3), {"x", "y"}); },
      {"2 coordinate names", "3 coordinates"});
}

TEST(WaypointTrajectoryBadInput, NoCoordinates) {
  expect_error_mentioning([] { WaypointTrajectory(Eigen::Vector2d(0, 1), Eigen::MatrixXd::Zero(2, 0)); },
                          {"no coordinates"});
}

TEST(WaypointTrajectoryBadInput, EqualTimes) {
  expect_error_mentioning([] { WaypointTrajectory(Eigen::Vector3d(0, 1, 1), Eigen::MatrixXd::Zero(3, 1)); },
                          {"waypoint 2 time 1 s", "waypoint 1", "strictly increasing"});
}

TEST(WaypointTrajectoryBadInput, DecreasingTimes) {
  expect_error_mentioning([] { WaypointTrajectory(Eigen::Vector3d(0, 2, 1.5), Eigen::MatrixXd::Zero(3, 1)); },
                          {"waypoint 2 time 1.5 s", "waypoint 1 time 2 s", "strictly increasing"});
}

TEST(WaypointTrajectoryBadInput, NaNTime) {
  expect_error_mentioning(
      [] { WaypointTrajectory(Eigen::Vector3d(0, std::nan(""), 2), Eigen::MatrixXd::Zero(3, 1)); },
      {"waypoint 1 time", "nan", "finite"});
}

TEST(WaypointTrajectoryBadInput, InfiniteCoordinate) {
  Eigen::MatrixXd points = Eigen::MatrixXd::Zero(3, 3);
  points(2, 1) = std::numeric_limits<double>::infinity();
  expect_error_mentioning([&] { WaypointTrajectory(Eigen::Vector3d(0, 1, 2), points, {"x", "y", "z"}); },
                          {"waypoint 2 coordinate y", "inf", "finite"});
}

TEST(WaypointTrajectoryBadInput, NaNEvaluationTime) {
  const WaypointTrajectory trajectory(Eigen::Vector2d(0, 1), Eigen::MatrixXd::Zero(2, 1));
  expect_error_mentioning([&] { (void)trajectory.sample(std::nan("")); }, {"evaluation time", "nan"});
}

TEST(WaypointTiming, SegmentDurationIsDistanceOverMaximumSpeed) {
  Eigen::MatrixXd points(3, 3);
  points << -0.35, 0.2, 0.0,  //
      -0.35, 0.2, 0.25,       //
      -0.05, 0.6, 0.25;       // 0.5 m from the previous one (3-4-5 triangle)
  const Eigen::VectorXd times = times_from_max_speed(points);  // default 0.1 m/s
  ASSERT_EQ(times.size(), 3);
  EXPECT_DOUBLE_EQ(times(0), 0.0);
  EXPECT_NEAR(times(1), 2.5, 1e-12);  // the obstacle case: 0.25 m at 0.1 m/s
  EXPECT_NEAR(times(2), 7.5, 1e-12);
  const Eigen::VectorXd slow = times_from_max_speed(points, 0.05, 1.0);
  EXPECT_NEAR(slow(1), 6.0, 1e-12);
  EXPECT_NEAR(slow(2), 16.0, 1e-12);
}

TEST(WaypointTimingBadInput, IdenticalConsecutiveWaypoints) {
  expect_error_mentioning([] { (void)times_from_max_speed(Eigen::MatrixXd::Ones(3, 2)); },
                          {"waypoints 0 and 1", "identical"});
}

TEST(WaypointTimingBadInput, NonPositiveMaximumSpeed) {
  expect_error_mentioning([] { (void)times_from_max_speed(Eigen::MatrixXd::Identity(2, 2), 0.0); },
                          {"maximum speed is 0"});
}

TEST(WaypointTimingBadInput, NaNWaypoint) {
  Eigen::MatrixXd points = Eigen::MatrixXd::Identity(2, 2);
  points(1, 0) = std::nan("");
  expect_error_mentioning([&] { (void)times_from_max_speed(points); }, {"waypoint 1 coordinate 0", "nan"});
}
