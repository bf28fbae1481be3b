// Problems without an optimum and bad input: the status says so, the message names the
// culprit, and x is never NaN.
#include "qp_test_support.hpp"

#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace wbtune::qp {
namespace {

using ::testing::HasSubstr;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

QpProblem small_problem() {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::Vector2d(1.0, -1.0);
  return p;
}

QpResult solve(const QpProblem& p, ActiveSetSettings settings = {}) {
  ActiveSetSolver solver(settings);
  QpResult r = solver.solve(p);
  EXPECT_TRUE(r.x.allFinite());
  return r;
}

TEST(QpFailures, ContradictoryRowsAreInfeasible) {
  QpProblem p = small_problem();  // x0 >= 1 and x0 <= 0, through two rows of C
  p.C.resize(2, 2);
  p.C << 1, 0, 1, 0;
  p.c_lower = Eigen::Vector2d(1.0, -inf);
  p.c_upper = Eigen::Vector2d(inf, 0.0);
  const QpResult r = solve(p);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_THAT(r.message, HasSubstr("infeasible"));
}

TEST(QpFailures, InconsistentEqualitiesAreInfeasible) {
  QpProblem p = small_problem();  // x0 + x1 = 1 and 2 x0 + 2 x1 = 3
  p.A_eq.resize(2, 2);
  p.A_eq << 1, 1, 2, 2;
  p.b_eq = Eigen::Vector2d(1.0, 3.0);
  const QpResult r = solve(p);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_THAT(r.message, HasSubstr("row 1 of A_eq"));
}

TEST(QpFailures, EqualityOutsideTheBoundsIsInfeasible) {
  QpProblem p = small_problem();  // x0 + x1 = 5 with both in [0, 1]
  p.A_eq = Eigen::RowVector2d(1.0, 1.0);
  p.b_eq = Eigen::VectorXd::Constant(1, 5.0);
  p.x_lower = Eigen::Vector2d(0.0, 0.0);
  p.x_upper = Eigen::Vector2d(1.0, 1.0);
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpFailures, InfeasibleRandomProblem) {
  // A feasible random problem made infeasible by one extra row: c' x >= max of c' x over the box + 1.
  std::mt19937_64 rng(3);
  RandomQpSpec spec;
  spec.variables = 15;
  spec.equalities = 3;
  spec.inequality_rows = 10;
  spec.bounded_variables = 15;
  spec.active = 6;
  QpProblem p = make_known_optimum_qp(spec, rng).problem;
  const Eigen::RowVectorXd c = Eigen::RowVectorXd::Ones(15);
  double box_max = 0.0;
  for (int j = 0; j < 15; ++j) box_max += p.x_upper[j];
  p.C.conservativeResize(11, Eigen::NoChange);
  p.C.row(10) = c;
  p.c_lower.conservativeResize(11);
  p.c_upper.conservativeResize(11);
  p.c_lower[10] = box_max + 1.0;
  p.c_upper[10] = inf;
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpFailures, NonConvexHessians) {
  for (const Eigen::Vector2d& diagonal : {Eigen::Vector2d(1.0, -1.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 0.0)}) {
    QpProblem p = small_problem();
    p.H = diagonal.asDiagonal();
    const QpResult r = solve(p);
    EXPECT_EQ(r.status, QpStatus::NotConvex) << diagonal.transpose();
    EXPECT_THAT(r.message, HasSubstr("positive definite"));
  }
  QpProblem rank_one = small_problem();  // PSD, singular, not diagonal
  rank_one.H << 1, 1, 1, 1;
  EXPECT_EQ(solve(rank_one).status, QpStatus::NotConvex);
}

TEST(QpFailures, InvalidInputNamesTheCulprit) {
  std::mt19937_64 rng(4);
  RandomQpSpec spec;
  spec.variables = 8;
  spec.equalities = 2;
  spec.inequality_rows = 20;
  spec.bounded_variables = 8;
  spec.active = 4;
  const QpProblem good = make_known_optimum_qp(spec, rng).problem;
  ASSERT_EQ(solve(good).status, QpStatus::Optimal);
  struct Case {
    const char* expected_message;
    void (*corrupt)(QpProblem&);
  };
  const Case cases[] = {
      {"row 17 of C has NaN", [](QpProblem& p) { p.C(17, 3) = nan; }},
      {"row 2 of H has inf", [](QpProblem& p) { p.H(2, 2) = inf; }},
      {"g[5] is NaN", [](QpProblem& p) { p.g[5] = nan; }},
      {"b_eq[1] is inf", [](QpProblem& p) { p.b_eq[1] = -inf; }},
      {"g has 7 entries, expected 8", [](QpProblem& p) { p.g.conservativeResize(7); }},
      {"A_eq has 9 columns, expected 8", [](QpProblem& p) { p.A_eq.conservativeResize(Eigen::NoChange, 9); }},
      {"c_upper has 19 entries", [](QpProblem& p) { p.c_upper.conservativeResize(19); }},
      {"x_lower has 3 entries", [](QpProblem& p) { p.x_lower.conservativeResize(3); }},
      {"c_lower[4] = 3 > c_upper[4] = 1", [](QpProblem& p) { p.c_lower[4] = 3.0; p.c_upper[4] = 1.0; }},
      {"x_upper[6] is NaN", [](QpProblem& p) { p.x_upper[6] = nan; }},
      {"c_lower[0] is +inf", [](QpProblem& p) { p.c_lower[0] = inf; }},
      {"H is not symmetric", [](QpProblem& p) { p.H(0, 1) += 0.5; }},
      {"expected a square matrix", [](QpProblem& p) { p.H.conservativeResize(8, 7); }},
      {"H is empty", [](QpProblem& p) { p = QpProblem{}; }},
  };
  for (const Case& c : cases) {
    QpProblem p = good;
    c.corrupt(p);
    const QpResult r = solve(p);
    EXPECT_EQ(r.status, QpStatus::InvalidInput) << c.expected_message;
    EXPECT_THAT(r.message, HasSubstr(c.expected_message));
  }
  ActiveSetSettings bad;
  bad.tolerance = -1.0;
  EXPECT_EQ(solve(good, bad).status, QpStatus::InvalidInput);
}

TEST(QpFailures, IterationLimitReturnsTheLastFiniteIterate) {
  std::mt19937_64 rng(12);
  const KnownOptimumQp known = make_known_optimum_qp(test::many_active_spec(), rng);
  ActiveSetSettings settings;
  settings.max_iterations = 5;  // ~30 constraints must become active
  ActiveSetSolver solver(settings);
  const QpResult r = solver.solve(known.problem);
  EXPECT_EQ(r.status, QpStatus::MaxIterations);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_THAT(r.message, HasSubstr("5 iterations"));
  // A failed solve leaves no warm start behind: the next solve with enough iterations is fine.
  ActiveSetSolver unlimited;
  EXPECT_EQ(unlimited.solve(known.problem).status, QpStatus::Optimal);
}

TEST(QpFailures, FailureDoesNotPoisonTheNextSolve) {
  ActiveSetSolver solver;
  QpProblem bad = small_problem();
  bad.g[0] = nan;
  EXPECT_EQ(solver.solve(bad).status, QpStatus::InvalidInput);
  const QpResult r = solver.solve(small_problem());
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], -1.0, 1e-12);  // x = -H^-1 g
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_NEAR(r.objective, -1.0, 1e-12);
}

TEST(QpFailures, StatusNames) {
  EXPECT_EQ(to_string(QpStatus::Optimal), "Optimal");
  EXPECT_EQ(to_string(QpStatus::Infeasible), "Infeasible");
  EXPECT_EQ(to_string(QpStatus::MaxIterations), "MaxIterations");
  EXPECT_EQ(to_string(QpStatus::NotConvex), "NotConvex");
  EXPECT_EQ(to_string(QpStatus::InvalidInput), "InvalidInput");
}

}  // namespace
}  // namespace wbtune::qp
