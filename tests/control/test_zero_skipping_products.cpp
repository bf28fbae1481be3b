// The assembly's zero-skipping products equal Eigen's dense ones on matrices with many exact
// zeros (whole zero columns and rows, scattered zeros), including strided blocks.
#include "wbtune/control/zero_skipping_products.hpp"

#include <gtest/gtest.h>

#include <random>

namespace wbtune::control {
namespace {

// Gaussian entries, each zero with probability `zero_fraction`, and column `zero_column` all zero.
Eigen::MatrixXd sparse_random(std::mt19937& rng, int rows, int cols, double zero_fraction, int zero_column) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = (j == zero_column || uniform(rng) < zero_fraction) ? 0.0 : normal(rng);
  return m;
}

TEST(ZeroSkippingProducts, ProductEqualsTheDenseOne) {
  std::mt19937 rng(1);
  for (const double zeros : {0.0, 0.5, 0.9, 1.0}) {
    SCOPED_TRACE("zero fraction " + std::to_string(zeros));
    const Eigen::MatrixXd a = sparse_random(rng, 26, 12, zeros, 3);
    const Eigen::MatrixXd b = sparse_random(rng, 12, 20, zeros, 7);
    const Eigen::MatrixXd start = sparse_random(rng, 26, 20, 0.0, -1);
    Eigen::MatrixXd out = start;
    add_product_skipping_zeros(out, a, b);
    EXPECT_LT((out - (start + a * b)).cwiseAbs().maxCoeff(), 1e-13);
    // Into a block of a larger matrix, from blocks: only the block changes.
    Eigen::MatrixXd big = Eigen::MatrixXd::Constant(40, 30, 7.0);
    const Eigen::MatrixXd a_big = sparse_random(rng, 30, 15, zeros, -1);
    add_product_skipping_zeros(big.block(2, 3, 26, 20), a_big.block(1, 2, 26, 12), b);
    EXPECT_LT((big.block(2, 3, 26, 20) - (Eigen::MatrixXd::Constant(26, 20, 7.0) + a_big.block(1, 2, 26, 12) * b))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-13);
    EXPECT_EQ(big.leftCols(3), Eigen::MatrixXd::Constant(40, 3, 7.0));
    EXPECT_EQ(big.topRows(2), Eigen::MatrixXd::Constant(2, 30, 7.0));
  }
}

TEST(ZeroSkippingProducts, OuterProductFillsTheLowerTriangleOnly) {
  std::mt19937 rng(2);
  std::vector<Eigen::Index> scratch;
  for (const double zeros : {0.0, 0.6, 1.0}) {
    SCOPED_TRACE("zero fraction " + std::to_string(zeros));
    const Eigen::VectorXd v = sparse_random(rng, 50, 1, zeros, -1);
    const Eigen::MatrixXd start = sparse_random(rng, 50, 50, 0.0, -1);
    Eigen::MatrixXd out = start;
    add_weighted_outer_product_lower(out, v, 0.3, scratch);
    const Eigen::MatrixXd expected = start + 0.3 * v * v.transpose();
    for (int col = 0; col < 50; ++col)
      for (int row = 0; row < 50; ++row) {
        if (row >= col) EXPECT_NEAR(out(row, col), expected(row, col), 1e-13);
        else EXPECT_EQ(out(row, col), start(row, col));
      }
  }
}

TEST(ZeroSkippingProducts, MirrorCopiesTheLowerTriangleUp) {
  std::mt19937 rng(3);
  Eigen::MatrixXd m = sparse_random(rng, 9, 9, 0.3, -1);
  const Eigen::MatrixXd lower = m.triangularView<Eigen::Lower>();
  mirror_lower_triangle(m);
  EXPECT_EQ(m, m.transpose());
  EXPECT_EQ(Eigen::MatrixXd(m.triangularView<Eigen::Lower>()), lower);
}

}  // namespace
}  // namespace wbtune::control
