// DenseCholesky against Eigen's LLT: the same factor and solves on random SPD matrices of
// the controller's sizes and on its badly conditioned QP, only the lower triangle read, and
// matrices that are not positive definite rejected.
#include "wbtune/qp/dense_cholesky.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace wbtune::qp {
namespace {

Eigen::MatrixXd random_matrix(std::mt19937_64& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

void expect_same_as_eigen(const Eigen::MatrixXd& H, double tolerance) {
  const Eigen::LLT<Eigen::MatrixXd> reference(H);
  ASSERT_EQ(reference.info(), Eigen::Success);
  DenseCholesky cholesky;
  ASSERT_TRUE(cholesky.compute(H));
  const Eigen::MatrixXd L_ref = reference.matrixL();
  EXPECT_LT(relative(cholesky.matrixL(), L_ref), tolerance);
  EXPECT_TRUE(cholesky.matrixL().triangularView<Eigen::StrictlyUpper>().toDenseMatrix().isZero(0.0));
  std::mt19937_64 rng(static_cast<unsigned>(H.rows()));
  const Eigen::VectorXd b = random_matrix(rng, static_cast<int>(H.rows()), 1);
  Eigen::VectorXd x = b;
  cholesky.solve_lower_in_place(x);
  EXPECT_LT(relative(x, reference.matrixL().solve(b)), tolerance);
  x = b;
  cholesky.solve_lower_transposed_in_place(x);
  EXPECT_LT(relative(x, reference.matrixU().solve(b)), tolerance);
  x = b;
  cholesky.solve_in_place(x);
  EXPECT_LT(relative(x, reference.solve(b)), tolerance);
}

TEST(DenseCholesky, SameFactorAndSolvesAsEigen) {
  std::mt19937_64 rng(1);
  for (const int n : {1, 2, 7, 32, 50, 70}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const Eigen::MatrixXd G = random_matrix(rng, n, n);
    expect_same_as_eigen(G * G.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n), 1e-10);
  }
}

TEST(DenseCholesky, ControllersBadlyConditionedHessian) {
  std::mt19937_64 rng(2);
  // H spans about ten decades (regularisation 1e-9); the factor itself is still accurate.
  expect_same_as_eigen(make_controller_structured_qp(rng).H, 1e-9);
}

TEST(DenseCholesky, ReadsOnlyTheLowerTriangleAndCanBeReused) {
  std::mt19937_64 rng(3);
  const Eigen::MatrixXd G = random_matrix(rng, 12, 12);
  const Eigen::MatrixXd H = G * G.transpose() + Eigen::MatrixXd::Identity(12, 12);
  Eigen::MatrixXd garbage_above = H;
  garbage_above.triangularView<Eigen::StrictlyUpper>().setConstant(std::numeric_limits<double>::quiet_NaN());
  DenseCholesky a, b;
  ASSERT_TRUE(a.compute(H));
  ASSERT_TRUE(b.compute(Eigen::MatrixXd::Identity(30, 30)));  // another size first
  ASSERT_TRUE(b.compute(garbage_above));
  EXPECT_EQ(a.matrixL(), b.matrixL());
}

TEST(DenseCholesky, RejectsMatricesThatAreNotPositiveDefinite) {
  DenseCholesky cholesky;
  Eigen::MatrixXd indefinite = Eigen::MatrixXd::Identity(5, 5);
  indefinite(3, 3) = -1.0;
  EXPECT_FALSE(cholesky.compute(indefinite));
  EXPECT_FALSE(cholesky.compute(Eigen::MatrixXd::Zero(4, 4)));
  Eigen::MatrixXd singular = Eigen::MatrixXd::Ones(3, 3);  // rank 1: second pivot is 0
  EXPECT_FALSE(cholesky.compute(singular));
  Eigen::MatrixXd with_nan = Eigen::MatrixXd::Identity(3, 3);
  with_nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(cholesky.compute(with_nan));
}

}  // namespace
}  // namespace wbtune::qp
