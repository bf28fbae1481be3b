// ActiveSetKkt: the optimum of a QP restricted to an active set taken as equalities, checked
// against the full KKT system solved independently (in long double for the badly conditioned
// controller problem), and its rejection of dependent normals.
#include "wbtune/qp/active_set_kkt.hpp"
#include "wbtune/qp/dense_cholesky.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <Eigen/LU>

#include <gtest/gtest.h>

#include <random>

namespace wbtune::qp {
namespace {

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

// [x; u] from  [H -N; N' 0] [x; u] = [-g; b]  by full-pivoting LU in long double.
LongVector kkt_reference(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& N,
                         const Eigen::VectorXd& b) {
  const Eigen::Index n = H.rows(), q = N.cols();
  LongMatrix K = LongMatrix::Zero(n + q, n + q);
  K.topLeftCorner(n, n) = H.cast<long double>();
  K.topRightCorner(n, q) = -N.cast<long double>();
  K.bottomLeftCorner(q, n) = N.transpose().cast<long double>();
  LongVector rhs(n + q);
  rhs.head(n) = -g.cast<long double>();
  rhs.tail(q) = b.cast<long double>();
  return K.fullPivLu().solve(rhs);
}

double relative_error(const Eigen::VectorXd& value, const LongVector& reference) {
  const long double scale = 1.0L + reference.cwiseAbs().maxCoeff();
  return static_cast<double>((value.cast<long double>() - reference).cwiseAbs().maxCoeff() / scale);
}

Eigen::MatrixXd random_spd(std::mt19937_64& rng, int n, double condition) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd G(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) G(i, j) = normal(rng);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(G);
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues[i] = std::pow(condition, -static_cast<double>(i) / (n - 1));
  const Eigen::MatrixXd H = Q * eigenvalues.asDiagonal() * Q.transpose();
  return 0.5 * (H + H.transpose());
}

Eigen::MatrixXd random_matrix(std::mt19937_64& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = normal(rng);
  return M;
}

TEST(ActiveSetKkt, MatchesTheFullKktSystem) {
  std::mt19937_64 rng(3);
  for (const int q : {1, 8, 29, 30}) {
    SCOPED_TRACE("q = " + std::to_string(q));
    const int n = 30;
    const Eigen::MatrixXd H = random_spd(rng, n, 1e4);
    const Eigen::VectorXd g = random_matrix(rng, n, 1), b = random_matrix(rng, q, 1);
    const Eigen::MatrixXd N = random_matrix(rng, n, q);
    DenseCholesky cholesky;
    ASSERT_TRUE(cholesky.compute(H));
    ActiveSetKkt kkt;
    ASSERT_TRUE(kkt.solve(cholesky, H, g, N, b, 1e-10));
    const LongVector reference = kkt_reference(H, g, N, b);
    EXPECT_LT(relative_error(kkt.x(), reference.head(n)), 1e-11);
    EXPECT_LT(relative_error(kkt.u(), reference.tail(q)), 1e-11);
    // The same object reused for another size gives that size's answer.
    const Eigen::MatrixXd N2 = N.leftCols(q / 2);
    ASSERT_TRUE(kkt.solve(cholesky, H, g, N2, b.head(q / 2), 1e-10));
    EXPECT_LT(relative_error(kkt.x(), kkt_reference(H, g, N2, b.head(q / 2)).head(n)), 1e-11);
  }
}

TEST(ActiveSetKkt, WithoutConstraintsGivesTheUnconstrainedMinimiser) {
  std::mt19937_64 rng(4);
  const Eigen::MatrixXd H = random_spd(rng, 12, 1e3);
  const Eigen::VectorXd g = random_matrix(rng, 12, 1);
  DenseCholesky cholesky;
  ASSERT_TRUE(cholesky.compute(H));
  ActiveSetKkt kkt;
  ASSERT_TRUE(kkt.solve(cholesky, H, g, Eigen::MatrixXd(12, 0), Eigen::VectorXd(0), 1e-10));
  EXPECT_EQ(kkt.u().size(), 0);
  EXPECT_LT((H * kkt.x() + g).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + g.cwiseAbs().maxCoeff()));
}

TEST(ActiveSetKkt, DependentNormalsAreRejected) {
  std::mt19937_64 rng(5);
  const int n = 15;
  const Eigen::MatrixXd H = random_spd(rng, n, 1e3);
  const Eigen::VectorXd g = random_matrix(rng, n, 1);
  DenseCholesky cholesky;
  ASSERT_TRUE(cholesky.compute(H));
  Eigen::MatrixXd N = random_matrix(rng, n, 5);
  N.col(3) = 2.0 * N.col(0) - 0.5 * N.col(2);
  const Eigen::VectorXd b = random_matrix(rng, 5, 1);
  ActiveSetKkt kkt;
  EXPECT_FALSE(kkt.solve(cholesky, H, g, N, b, 1e-10));
  N.col(3) += 1e-3 * random_matrix(rng, n, 1);  // now independent
  EXPECT_TRUE(kkt.solve(cholesky, H, g, N, b, 1e-10));
  // More normals than variables cannot be independent.
  EXPECT_FALSE(kkt.solve(cholesky, H, g, random_matrix(rng, n, n + 1), random_matrix(rng, n + 1, 1), 1e-10));
}

// The controller-structured QP's H spans about ten decades (regularisation 1e-9); its
// equalities fix the weak directions, so x is well determined although H^-1 g is huge.
TEST(ActiveSetKkt, StaysAccurateOnTheControllersBadlyConditionedHessian) {
  std::mt19937_64 rng(6);
  const QpProblem p = make_controller_structured_qp(rng);
  DenseCholesky cholesky;
  ASSERT_TRUE(cholesky.compute(p.H));
  const Eigen::MatrixXd N = p.A_eq.transpose();
  ActiveSetKkt kkt;
  ASSERT_TRUE(kkt.solve(cholesky, p.H, p.g, N, p.b_eq, 1e-10));
  const LongVector reference = kkt_reference(p.H, p.g, N, p.b_eq);
  EXPECT_LT(relative_error(kkt.x(), reference.head(p.variables())), 1e-9);
  EXPECT_LT(relative_error(kkt.u(), reference.tail(N.cols())), 1e-9);
}

}  // namespace
}  // namespace wbtune::qp
