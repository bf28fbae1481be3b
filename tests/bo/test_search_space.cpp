// Box scaling and the index-addressed grid.
#include "wbtune/bo/grid.hpp"
#include "wbtune/bo/search_space.hpp"

#include <gtest/gtest.h>

using namespace wbtune::bo;

TEST(SearchSpace, ScalesToTheUnitCubeAndBack) {
  const SearchSpace space(Eigen::Vector2d(0.0, 0.25), Eigen::Vector2d(0.25, 2.4));
  const Eigen::Vector2d omega(0.12, 1.25);  // the paper's obstacle waypoint
  const Eigen::VectorXd unit = space.to_unit(omega);
  EXPECT_NEAR(unit[0], 0.48, 1e-15);
  EXPECT_NEAR(unit[1], 1.0 / 2.15, 1e-15);
  EXPECT_LT((space.from_unit(unit) - omega).norm(), 1e-15);
}

TEST(Grid, TwentyStepsIncludeBothBoundsAndEnumerateEveryPointOnce) {
  const Grid grid({20, 20});
  EXPECT_EQ(grid.size(), 400);
  EXPECT_EQ(grid.unit_point(0), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(grid.unit_point(19), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(grid.unit_point(20), Eigen::Vector2d(0.0, 1.0 / 19.0));
  EXPECT_EQ(grid.unit_point(399), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(Grid({20, 20, 20, 20}).size(), 160000);
  // The chunked odometer walk produces exactly the points of the index formula.
  const Grid g3({3, 5, 4});
  Eigen::MatrixXd block(g3.size() - 7, 3);
  g3.unit_points(7, block.rows(), block);
  for (Eigen::Index r = 0; r < block.rows(); ++r) EXPECT_EQ(Eigen::VectorXd(block.row(r).transpose()), g3.unit_point(7 + r));
}
