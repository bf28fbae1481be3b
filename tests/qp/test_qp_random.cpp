// Random strictly convex feasible QPs: the answer must satisfy the KKT conditions, equal the
// optimum the problem was built around, and agree with ALGLIB's dense IPM.
#include "qp_test_support.hpp"

#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <gtest/gtest.h>

#include <string>

namespace wbtune::qp {
namespace {

using test::alglib_solution;
using test::kkt_residuals;
using test::relative_difference;

void expect_solves(const KnownOptimumQp& known, const std::string& label, bool compare_alglib = true) {
  SCOPED_TRACE(label);
  ActiveSetSolver solver;
  const QpResult r = solver.solve(known.problem);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  const test::KktResiduals kkt = kkt_residuals(known.problem, r);
  EXPECT_LT(kkt.stationarity, 1e-7);
  EXPECT_LT(kkt.primal, 1e-7);
  EXPECT_LT(kkt.dual, 1e-7);
  EXPECT_LT(kkt.complementarity, 1e-7);
  EXPECT_LT(relative_difference(r.x, known.x), 1e-6);
  EXPECT_NEAR(r.objective, known.objective, 1e-7 * (1.0 + std::abs(known.objective)));
  EXPECT_NEAR(r.objective, test::objective(known.problem, r.x), 1e-9 * (1.0 + std::abs(r.objective)));
  if (compare_alglib) {
    const auto reference = alglib_solution(known.problem);
    ASSERT_TRUE(reference.has_value());
    EXPECT_LT(relative_difference(r.x, *reference), 1e-6);
    EXPECT_NEAR(r.objective, test::objective(known.problem, *reference), 1e-6 * (1.0 + std::abs(r.objective)));
  }
}

TEST(QpRandom, MatchesKnownOptimumAndAlglibAcrossSizes) {
  std::mt19937_64 rng(20160601);
  for (const int n : {5, 10, 20, 40, 70, 100}) {
    for (int trial = 0; trial < 3; ++trial) {
      RandomQpSpec spec;
      spec.variables = n;
      spec.equalities = n / 5;
      spec.inequality_rows = 2 * n;
      spec.bounded_variables = n / 2;
      spec.active = n / 2;  // equalities + active = 70% of the variables
      spec.condition = trial == 2 ? 1e5 : 1e2;
      expect_solves(make_known_optimum_qp(spec, rng), "n=" + std::to_string(n) + " trial " + std::to_string(trial));
    }
  }
}

TEST(QpRandom, MultipliersEqualTheConstructedOnes) {
  // With strict complementarity and independent active normals the multipliers are unique.
  std::mt19937_64 rng(7);
  const RandomQpSpec spec = test::many_active_spec();
  const KnownOptimumQp known = make_known_optimum_qp(spec, rng);
  ActiveSetSolver solver;
  const QpResult r = solver.solve(known.problem);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_LT(relative_difference(r.y_eq, known.y_eq), 1e-6);
  EXPECT_LT(relative_difference(r.y_in, known.y_in), 1e-6);
  EXPECT_LT(relative_difference(r.y_x, known.y_x), 1e-6);
}

TEST(QpRandom, ManyActiveConstraints) {
  std::mt19937_64 rng(38);
  for (int trial = 0; trial < 4; ++trial)
    expect_solves(make_known_optimum_qp(test::many_active_spec(), rng), "trial " + std::to_string(trial));
}

// Every shape the controller builds today (test_qp_shapes checks them against the controller),
// against the known optimum: ALGLIB's dense IPM misses it by up to 3e-4 on some of these
// (nearly every row inactive), where the solver meets it to 1e-6.
TEST(QpRandom, ControllerShapedProblems) {
  std::mt19937_64 rng(39);
  for (const ControllerQpShape& shape : controller_qp_shapes())
    for (int trial = 0; trial < 4; ++trial)
      expect_solves(make_known_optimum_qp(shape.spec, rng), shape.key + " trial " + std::to_string(trial), false);
}

TEST(QpRandom, FullyActiveVertexAndUnconstrainedExtremes) {
  std::mt19937_64 rng(11);
  RandomQpSpec vertex;  // as many active constraints as variables: the optimum is a vertex
  vertex.variables = 12;
  vertex.equalities = 4;
  vertex.inequality_rows = 20;
  vertex.bounded_variables = 6;
  vertex.active = 8;
  expect_solves(make_known_optimum_qp(vertex, rng), "vertex");
  RandomQpSpec free_optimum;  // constraints present, none active
  free_optimum.variables = 15;
  free_optimum.equalities = 0;
  free_optimum.inequality_rows = 10;
  free_optimum.bounded_variables = 15;
  free_optimum.active = 0;
  expect_solves(make_known_optimum_qp(free_optimum, rng), "inactive constraints");
  RandomQpSpec only_equalities;
  only_equalities.variables = 10;
  only_equalities.equalities = 7;
  only_equalities.inequality_rows = 0;
  only_equalities.active = 0;
  expect_solves(make_known_optimum_qp(only_equalities, rng), "equalities only");
}

TEST(QpRandom, GenericProblemsAgreeWithAlglib) {
  // Not built around a known optimum: random data, with x = 0 strictly feasible.
  std::mt19937_64 rng(99);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.1, 1.0);
  for (const int n : {6, 25, 60}) {
    QpProblem p;
    const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
    p.H = B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    p.g = 10.0 * Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    p.A_eq = Eigen::MatrixXd::NullaryExpr(n / 4, n, [&] { return normal(rng); });
    p.b_eq = Eigen::VectorXd::Zero(n / 4);
    p.C = Eigen::MatrixXd::NullaryExpr(3 * n, n, [&] { return normal(rng); });
    p.c_lower = -Eigen::VectorXd::NullaryExpr(3 * n, [&] { return unit(rng); });
    p.c_upper = Eigen::VectorXd::NullaryExpr(3 * n, [&] { return unit(rng); });
    p.x_lower = -Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng); });
    p.x_upper = Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng); });
    SCOPED_TRACE("n=" + std::to_string(n));
    ActiveSetSolver solver;
    const QpResult r = solver.solve(p);
    ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
    EXPECT_LT(kkt_residuals(p, r).worst(), 1e-7);
    const auto reference = alglib_solution(p);
    ASSERT_TRUE(reference.has_value());
    EXPECT_LT(relative_difference(r.x, *reference), 1e-6);
    EXPECT_NEAR(r.objective, test::objective(p, *reference), 1e-6 * (1.0 + std::abs(r.objective)));
  }
}

}  // namespace
}  // namespace wbtune::qp
