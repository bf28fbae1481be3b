// Degenerate but well-posed QPs: duplicate and redundant constraints, dependent consistent
// equalities, weakly active constraints at a vertex, equalities written as lower == upper.
#include "qp_test_support.hpp"

#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wbtune::qp {
namespace {

using test::kkt_residuals;
using test::relative_difference;
constexpr double inf = std::numeric_limits<double>::infinity();

void expect_optimum(const QpProblem& p, const Eigen::VectorXd& expected_x) {
  for (const bool warm : {false, true}) {
    SCOPED_TRACE(warm ? "warm re-solve" : "cold");
    static ActiveSetSolver solver;
    if (!warm) solver.clear_warm_start();
    const QpResult r = solver.solve(p);
    ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
    EXPECT_LT(kkt_residuals(p, r).worst(), 1e-7);
    EXPECT_LT(relative_difference(r.x, expected_x), 1e-7);
  }
}

TEST(QpDegenerate, DuplicateAndScaledCopiesOfActiveRows) {
  std::mt19937_64 rng(5);
  RandomQpSpec spec;
  spec.variables = 25;
  spec.equalities = 5;
  spec.inequality_rows = 30;
  spec.bounded_variables = 10;
  spec.active = 12;
  const KnownOptimumQp known = make_known_optimum_qp(spec, rng);
  QpProblem p = known.problem;
  const Eigen::Index m = p.C.rows();
  // Each row twice more: an exact copy and a copy scaled by 3 (bounds scaled alike).
  p.C.conservativeResize(3 * m, Eigen::NoChange);
  p.c_lower.conservativeResize(3 * m);
  p.c_upper.conservativeResize(3 * m);
  p.C.middleRows(m, m) = known.problem.C;
  p.c_lower.segment(m, m) = known.problem.c_lower;
  p.c_upper.segment(m, m) = known.problem.c_upper;
  p.C.bottomRows(m) = 3.0 * known.problem.C;
  p.c_lower.tail(m) = 3.0 * known.problem.c_lower;
  p.c_upper.tail(m) = 3.0 * known.problem.c_upper;
  expect_optimum(p, known.x);
}

TEST(QpDegenerate, LinearlyDependentConsistentEqualities) {
  std::mt19937_64 rng(6);
  RandomQpSpec spec;
  spec.variables = 20;
  spec.equalities = 6;
  spec.inequality_rows = 20;
  spec.bounded_variables = 20;
  spec.active = 8;
  const KnownOptimumQp known = make_known_optimum_qp(spec, rng);
  QpProblem p = known.problem;
  // Three more equalities, each a combination of the originals (with consistent b), and a duplicate.
  Eigen::MatrixXd combination(4, 6);
  combination << 1, 2, 0, 0, -1, 0,  //
      0, 0, 0.5, 0.5, 0, 0,          //
      3, 0, 0, 0, 0, -2,             //
      0, 1, 0, 0, 0, 0;
  p.A_eq.conservativeResize(10, Eigen::NoChange);
  p.b_eq.conservativeResize(10);
  p.A_eq.bottomRows(4) = combination * known.problem.A_eq;
  p.b_eq.tail(4) = combination * known.problem.b_eq;
  expect_optimum(p, known.x);
}

TEST(QpDegenerate, ManyWeaklyActiveConstraintsAtAVertex) {
  std::mt19937_64 rng(8);
  RandomQpSpec spec;
  spec.variables = 30;
  spec.equalities = 6;
  spec.inequality_rows = 40;
  spec.bounded_variables = 15;
  spec.active = 8;
  spec.weakly_active = 16;  // 6 + 8 + 16 = 30: a vertex where most constraints have zero multiplier
  const KnownOptimumQp known = make_known_optimum_qp(spec, rng);
  expect_optimum(known.problem, known.x);
}

TEST(QpDegenerate, MoreActiveConstraintsThanVariables) {
  // min (x+1)^2 + (y+1)^2  s.t. x >= 0, y >= 0, x + y >= 0, x - y <= 0, x - y >= 0: optimum (0, 0),
  // five constraints active in two dimensions.
  QpProblem p;
  p.H = 2.0 * Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::Vector2d(2.0, 2.0);
  p.C.resize(3, 2);
  p.C << 1, 1, 1, -1, 1, -1;
  p.c_lower = Eigen::Vector3d(0.0, -inf, 0.0);
  p.c_upper = Eigen::Vector3d(inf, 0.0, inf);
  p.x_lower = Eigen::Vector2d(0.0, 0.0);
  p.x_upper = Eigen::Vector2d(inf, inf);
  expect_optimum(p, Eigen::Vector2d::Zero());
}

TEST(QpDegenerate, EqualBoundsActAsEqualities) {
  // min |x - (1, 2, 3)|^2 with x0 + x1 pinned to 1 through a row of C and x2 fixed by its bounds.
  QpProblem p;
  p.H = 2.0 * Eigen::MatrixXd::Identity(3, 3);
  p.g = -2.0 * Eigen::Vector3d(1.0, 2.0, 3.0);
  p.C = Eigen::RowVector3d(1.0, 1.0, 0.0);
  p.c_lower = Eigen::VectorXd::Constant(1, 1.0);
  p.c_upper = Eigen::VectorXd::Constant(1, 1.0);
  p.x_lower = Eigen::Vector3d(-inf, -inf, 0.5);
  p.x_upper = Eigen::Vector3d(inf, inf, 0.5);
  // Projection of (1, 2) onto x0 + x1 = 1 is (0, 1).
  expect_optimum(p, Eigen::Vector3d(0.0, 1.0, 0.5));
  ActiveSetSolver solver;
  const QpResult r = solver.solve(p);
  // Stationarity by hand: 2(x - target) + y_in * (1, 1, 0) + y_x = 0.
  EXPECT_NEAR(r.y_in[0], 2.0, 1e-9);
  EXPECT_NEAR(r.y_x[2], 5.0, 1e-9);
}

TEST(QpDegenerate, ZeroRowsAreHarmlessWhenSatisfied) {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::Vector2d(-1.0, -1.0);
  p.A_eq = Eigen::MatrixXd::Zero(1, 2);
  p.b_eq = Eigen::VectorXd::Zero(1);
  p.C = Eigen::MatrixXd::Zero(1, 2);
  p.c_lower = Eigen::VectorXd::Constant(1, -1.0);
  p.c_upper = Eigen::VectorXd::Constant(1, 1.0);
  expect_optimum(p, Eigen::Vector2d(1.0, 1.0));
}

}  // namespace
}  // namespace wbtune::qp
