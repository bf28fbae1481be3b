#include "wbtune/trajectory/optimizable_trajectory.hpp"

#include "../common/expect_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using wbtune::trajectory::CoordinateKind;
using wbtune::trajectory::GridResolution;
using wbtune::trajectory::MinMaxBoundsOptions;
using wbtune::trajectory::OptimizableTrajectory;
using wbtune::trajectory::VariableKind;
using wbtune::trajectory::WaypointTrajectory;

namespace {

// Obstacle scenario (paper eq. 18): z from 0 to 0.25 m in 2.5 s.
WaypointTrajectory obstacle_trajectory() {
  Eigen::MatrixXd points(2, 1);
  points << 0.0, 0.25;
  return WaypointTrajectory(Eigen::Vector2d(0.0, 2.5), points, {"z"});
}

// Obstacle scenario with the optimisation waypoint of eq. 19: omega = [z', t'].
OptimizableTrajectory obstacle_problem() {
  OptimizableTrajectory problem(obstacle_trajectory());
  const int index = problem.insert_waypoint(1.25);
  problem.select(index, {"z"}, true);
  return problem;
}

// Heavy-weight scenario: start S, middle S + (0.10, 0.10, 0.05) at 3 s, goal S + (0.15, 0.25, 0).
WaypointTrajectory weight_trajectory() {
  const Eigen::RowVector3d start(0.1, -0.2, 0.45);
  Eigen::MatrixXd points(3, 3);
  points.row(0) = start;
  points.row(1) = start + Eigen::RowVector3d(0.10, 0.10, 0.05);
  points.row(2) = start + Eigen::RowVector3d(0.15, 0.25, 0.0);
  return WaypointTrajectory(Eigen::Vector3d(0.0, 3.0, 6.3), points, {"x", "y", "z"});
}

}  // namespace

TEST(OptimizableTrajectory, ObstacleOptimisationWaypointIsHalfWayUp) {
  const auto problem = obstacle_problem();
  ASSERT_EQ(problem.size(), 2);
  // Our minimum-jerk profile is symmetric, so xi(1.25 s) = 0.125 m exactly; the paper prints
  // 0.12 m (rounded, from its GP-mean generator).
  const Eigen::VectorXd omega = problem.omega();
  EXPECT_NEAR(omega(0), 0.125, 1e-15);
  EXPECT_EQ(omega(1), 1.25);
  EXPECT_EQ(problem.variables()[0].name, "z'");
  EXPECT_EQ(problem.variables()[0].kind, VariableKind::Position);
  EXPECT_EQ(problem.variables()[1].name, "t'");
  EXPECT_EQ(problem.variables()[1].kind, VariableKind::Time);
  EXPECT_EQ(problem.variables()[1].waypoint, 1);
  EXPECT_EQ(problem.trajectory().waypoint_count(), 3);
}

TEST(OptimizableTrajectory, InsertingAWaypointLeavesTheTrajectoryUnchanged) {
  for (double inserted_at : {0.7, 2.2, 4.1}) {
    OptimizableTrajectory problem(weight_trajectory());
    problem.insert_waypoint(inserted_at);
    const WaypointTrajectory original = weight_trajectory();
    for (double t = -0.5; t < 7.0; t += 0.0123) {
      const auto a = original.sample(t);
      const auto b = problem.trajectory().sample(t);
      EXPECT_LT((a.position - b.position).cwiseAbs().maxCoeff(), 1e-12) << "t = " << t;
      EXPECT_LT((a.velocity - b.velocity).cwiseAbs().maxCoeff(), 1e-11) << "t = " << t;
      EXPECT_LT((a.acceleration - b.acceleration).cwiseAbs().maxCoeff(), 1e-10) << "t = " << t;
    }
  }
}

TEST(OptimizableTrajectory, SetOmegaMovesTheWaypointAndRebuilds) {
  auto problem = obstacle_problem();
  problem.set_omega(std::vector<double>{0.2, 1.0});
  EXPECT_NEAR(problem.trajectory().position(1.0)(0), 0.2, 1e-12);
  EXPECT_EQ(problem.trajectory().times()(1), 1.0);
  EXPECT_EQ(problem.omega(), Eigen::Vector2d(0.2, 1.0));
  // Start and goal stay where they were.
  EXPECT_EQ(problem.trajectory().position(0.0)(0), 0.0);
  EXPECT_EQ(problem.trajectory().position(2.5)(0), 0.25);
  // Rebuilt spline is still at rest at the ends, and moving the waypoint earlier and higher
  // makes the motion faster early on (the paper's optimum).
  EXPECT_LT(problem.trajectory().sample(2.5).velocity.norm(), 1e-12);
  EXPECT_GT(problem.trajectory().position(0.5)(0), obstacle_trajectory().position(0.5)(0));
}

TEST(OptimizableTrajectory, SelectingAnOriginalWaypointNamesItsCoordinatesAndTime) {
  OptimizableTrajectory problem(weight_trajectory());
  problem.select(1, {"x", "y", "z"}, true);
  std::vector<std::string> names;
  for (const auto& v : problem.variables()) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x_1", "y_1", "z_1", "t_1"}));
  const Eigen::Vector4d expected(0.2, -0.1, 0.5, 3.0);
  EXPECT_LT((problem.omega() - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(OptimizableTrajectory, SelectedVariablesFollowTheirWaypointAcrossInsertions) {
  OptimizableTrajectory problem(weight_trajectory());
  problem.select(1, {"z"}, false);
  const int first = problem.insert_waypoint(1.5);   // before waypoint 1: it becomes waypoint 2
  const int second = problem.insert_waypoint(5.0);  // after it
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 3);
  problem.select(first, {"y"}, true);
  problem.select(second, {"x"}, false);
  ASSERT_EQ(problem.size(), 4);
  EXPECT_EQ(problem.variables()[0].name, "z_1");
  EXPECT_EQ(problem.variables()[0].waypoint, 2);
  EXPECT_EQ(problem.omega()(0), 0.5);
  EXPECT_EQ(problem.variables()[1].name, "y'");
  EXPECT_EQ(problem.variables()[2].name, "t'");
  EXPECT_EQ(problem.variables()[3].name, "x'2");
}

TEST(OptimizableTrajectory, MinMaxBoundsOfTheObstacleCase) {
  const auto problem = obstacle_problem();
  const auto paper = problem.min_max_bounds();
  EXPECT_EQ(paper.lower, Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(paper.upper, Eigen::Vector2d(0.25, 2.5));
  // The authors' code: t' in [0.25, 2.4] s.
  const auto code = problem.min_max_bounds({.time_margin_start = 0.25, .time_margin_end = 0.1});
  EXPECT_EQ(code.lower, Eigen::Vector2d(0.0, 0.25));
  EXPECT_NEAR(code.upper(0), 0.25, 0.0);
  EXPECT_NEAR(code.upper(1), 2.4, 1e-15);
}

TEST(OptimizableTrajectory, BoxBoundsAroundTheWeightScenarioMiddleWaypoint) {
  OptimizableTrajectory problem(weight_trajectory());
  problem.select(1, {"x", "y", "z"}, true);
  const auto bounds = problem.box_bounds(Eigen::Vector4d(0.05, 0.05, 0.02, 1.0));
  EXPECT_LT((bounds.lower - Eigen::Vector4d(0.15, -0.15, 0.48, 2.0)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((bounds.upper - Eigen::Vector4d(0.25, -0.05, 0.52, 4.0)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(OptimizableTrajectory, GridResolutionPerVariableKind) {
  const auto problem = obstacle_problem();
  EXPECT_EQ(problem.grid_resolution(), Eigen::Vector2d(0.03, 2.5 / 20));
  EXPECT_EQ(problem.grid_resolution({.position = 0.02, .joint = 0.1, .time_steps = 10}), Eigen::Vector2d(0.02, 0.25));
  Eigen::MatrixXd joints(2, 2);
  joints << 0.0, 0.3, 0.5, -0.2;
  OptimizableTrajectory joint_problem(WaypointTrajectory(Eigen::Vector2d(0, 4), joints, {"r_elbow", "r_wrist"}),
                                      CoordinateKind::Joint);
  joint_problem.select(joint_problem.insert_waypoint(2.0), {"r_elbow"}, true);
  EXPECT_EQ(joint_problem.variables()[0].kind, VariableKind::Joint);
  EXPECT_EQ(joint_problem.grid_resolution(), Eigen::Vector2d(0.05, 0.2));
}

TEST(OptimizableTrajectory, GridEndPointsComputedInFloatingPointAreInsideTheBounds) {
  auto problem = obstacle_problem();
  problem.set_bounds(problem.min_max_bounds({.time_margin_start = 0.25, .time_margin_end = 0.1}));
  const auto& b = problem.bounds();
  // The last of 20 grid points, lower + 19 * step, may differ from upper by an ulp.
  const Eigen::VectorXd last = b.lower + 19.0 * ((b.upper - b.lower) / 19.0);
  EXPECT_NO_THROW(problem.set_omega(last));
  EXPECT_NO_THROW(problem.set_omega(b.lower));
}

TEST(OptimizableTrajectoryBadInput, OmegaOfTheWrongSize) {
  auto problem = obstacle_problem();
  expect_error_mentioning([&] { problem.set_omega(Eigen::Vector3d(0.1, 1.0, 2.0)); },
                          {"3 values", "expected 2"});
}

TEST(OptimizableTrajectoryBadInput, OmegaOutsideItsBounds) {
  auto problem = obstacle_problem();
  problem.set_bounds(problem.min_max_bounds({.time_margin_start = 0.25, .time_margin_end = 0.1}));
  expect_error_mentioning([&] { problem.set_omega(Eigen::Vector2d(0.1, 2.45)); },
                          {"t' = 2.45 s", "outside its bounds [0.25, 2.4]"});
  expect_error_mentioning([&] { problem.set_omega(Eigen::Vector2d(-0.01, 1.0)); }, {"z' = -0.01 m", "[0, 0.25]"});
  // Nothing changed.
  EXPECT_EQ(problem.omega(), Eigen::Vector2d(0.125, 1.25));
}

TEST(OptimizableTrajectoryBadInput, OmegaWithNaN) {
  auto problem = obstacle_problem();
  expect_error_mentioning([&] { problem.set_omega(Eigen::Vector2d(std::nan(""), 1.0)); }, {"z' is nan"});
}

TEST(OptimizableTrajectoryBadInput, OmegaMakingTimesNonIncreasing) {
  auto problem = obstacle_problem();
  // Inside eq. 17's [0, 2.5] but on top of the goal waypoint's time.
  problem.set_bounds(problem.min_max_bounds());
  expect_error_mentioning([&] { problem.set_omega(Eigen::Vector2d(0.1, 2.5)); },
                          {"waypoint 2 time 2.5 s is not after waypoint 1 time 2.5 s", "t'", "strictly increasing"});
  expect_error_mentioning([&] { problem.set_omega(Eigen::Vector2d(0.1, 0.0)); },
                          {"waypoint 1 time 0 s is not after waypoint 0 time 0 s"});
  EXPECT_EQ(problem.omega(), Eigen::Vector2d(0.125, 1.25));
  EXPECT_NEAR(problem.trajectory().position(1.25)(0), 0.125, 1e-15);
}

TEST(OptimizableTrajectoryBadInput, InsertingOutsideOrOnAWaypointTime) {
  OptimizableTrajectory problem(weight_trajectory());
  expect_error_mentioning([&] { problem.insert_waypoint(6.3); }, {"t' = 6.3 s", "strictly between", "(0 s, 6.3 s)"});
  expect_error_mentioning([&] { problem.insert_waypoint(-1.0); }, {"t' = -1 s"});
  expect_error_mentioning([&] { problem.insert_waypoint(3.0); }, {"equals the time of waypoint 1"});
  EXPECT_EQ(problem.trajectory().waypoint_count(), 3);
}

TEST(OptimizableTrajectoryBadInput, SelectingAnUnknownCoordinateOrWaypoint) {
  OptimizableTrajectory problem(weight_trajectory());
  expect_error_mentioning([&] { problem.select(1, {"q"}, false); }, {"no coordinate \"q\"", "available: x, y, z"});
  expect_error_mentioning([&] { problem.select(3, {"x"}, false); }, {"waypoint 3 does not exist", "3 waypoints"});
  EXPECT_EQ(problem.size(), 0);
}

TEST(OptimizableTrajectoryBadInput, SelectingAVariableTwice) {
  OptimizableTrajectory problem(weight_trajectory());
  problem.select(1, {"x"}, true);
  expect_error_mentioning([&] { problem.select(1, {"y", "x"}, false); }, {"x_1 is selected twice"});
  expect_error_mentioning([&] { problem.select(1, {}, true); }, {"t_1 is selected twice"});
  EXPECT_EQ(problem.size(), 2);
}

TEST(OptimizableTrajectoryBadInput, EmptyMinMaxInterval) {
  // x is 0.2 at every waypoint: eq. 17 would give the empty interval [0.2, 0.2].
  Eigen::MatrixXd points(2, 2);
  points << 0.2, 0.0, 0.2, 0.25;
  OptimizableTrajectory problem(WaypointTrajectory(Eigen::Vector2d(0, 2.5), points, {"x", "z"}));
  problem.select(problem.insert_waypoint(1.0), {"x"}, false);
  expect_error_mentioning([&] { (void)problem.min_max_bounds(); }, {"x'", "empty interval [0.2, 0.2]"});
}

TEST(OptimizableTrajectoryBadInput, BoundsThatExcludeTheCurrentOmega) {
  auto problem = obstacle_problem();
  wbtune::trajectory::SearchBounds bounds{Eigen::Vector2d(0.0, 1.5), Eigen::Vector2d(0.25, 2.4)};
  expect_error_mentioning([&] { problem.set_bounds(bounds); }, {"current omega", "t' = 1.25 s", "[1.5, 2.4]"});
  EXPECT_EQ(problem.bounds().lower.size(), 0);
}

TEST(OptimizableTrajectoryBadInput, NonPositiveBoxHalfWidth) {
  auto problem = obstacle_problem();
  expect_error_mentioning([&] { (void)problem.box_bounds(Eigen::Vector2d(0.05, 0.0)); },
                          {"half-width of t' is 0"});
}
