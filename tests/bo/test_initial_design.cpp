// Sobol points (known first points, stratification in all 21 dimensions) and Latin hypercube.
#include "wbtune/bo/initial_design.hpp"
#include "wbtune/bo/sobol_sequence.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace wbtune::bo;

TEST(Sobol, FirstPointsOfTheUnshiftedSequence) {
  // Gray-code order: 0, then 1/2, then (3/4, 1/4), (1/4, 3/4), (3/8, 3/8), (7/8, 7/8) in 2-D.
  SobolSequence s(2);
  const double expected[6][2] = {{0, 0}, {0.5, 0.5}, {0.75, 0.25}, {0.25, 0.75}, {0.375, 0.375}, {0.875, 0.875}};
  for (const auto& e : expected) {
    const Eigen::VectorXd p = s.next();
    EXPECT_EQ(p[0], e[0]);
    EXPECT_EQ(p[1], e[1]);
  }
}

TEST(Sobol, EveryDimensionIsStratifiedAndEveryPairIsANet) {
  // The first 2^m points put exactly one point into each interval [k/2^m, (k+1)/2^m) of every
  // coordinate; in every pair of coordinates the first 2^m points hit each of the 2^m boxes of
  // size 2^-a x 2^-(m-a) at most 2^t times for a small t (quality of the direction numbers).
  const int m = 8, count = 1 << m;
  SobolSequence s(SobolSequence::max_dimension);
  Eigen::MatrixXd points(count, SobolSequence::max_dimension);
  for (int i = 0; i < count; ++i) points.row(i) = s.next().transpose();
  for (int d = 0; d < SobolSequence::max_dimension; ++d) {
    std::set<int> cells;
    for (int i = 0; i < count; ++i) cells.insert(static_cast<int>(points(i, d) * count));
    EXPECT_EQ(static_cast<int>(cells.size()), count) << "dimension " << d;
  }
  for (int d1 = 0; d1 < SobolSequence::max_dimension; ++d1)
    for (int d2 = d1 + 1; d2 < SobolSequence::max_dimension; ++d2) {
      const int a = m / 2;
      std::vector<int> hits(count, 0);
      for (int i = 0; i < count; ++i)
        ++hits[static_cast<int>(points(i, d1) * (1 << a)) * (1 << (m - a)) + static_cast<int>(points(i, d2) * (1 << (m - a)))];
      EXPECT_LE(*std::max_element(hits.begin(), hits.end()), 8) << "dimensions " << d1 << ", " << d2;
    }
}

TEST(InitialDesign, LatinHypercubeHasOnePointPerStratumInEveryDimension) {
  Random random(4);
  const Eigen::MatrixXd p = make_initial_design(InitialDesignType::latin_hypercube, 10, 5, random);
  for (int d = 0; d < 5; ++d) {
    std::set<int> strata;
    for (int i = 0; i < 10; ++i) strata.insert(static_cast<int>(p(i, d) * 10));
    EXPECT_EQ(strata.size(), 10u);
  }
}

TEST(InitialDesign, ShiftedSobolDependsOnTheSeedAndStaysInTheCube) {
  Random r1(1), r2(2);
  const Eigen::MatrixXd a = make_initial_design(InitialDesignType::sobol, 16, 3, r1);
  const Eigen::MatrixXd b = make_initial_design(InitialDesignType::sobol, 16, 3, r2);
  EXPECT_GT((a - b).norm(), 0.1);
  EXPECT_GE(a.minCoeff(), 0.0);
  EXPECT_LT(a.maxCoeff(), 1.0);
}
