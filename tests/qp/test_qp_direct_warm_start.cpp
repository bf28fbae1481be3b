// The direct warm start (previous active set solved in one factorisation) gives the same x
// and multipliers as the dual method, and hands over to the dual method whenever the previous
// active set is not the optimum: a constraint that must be released, a new violated one, or
// normals that became dependent.
#include "qp_test_support.hpp"

#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/qp_io.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

namespace wbtune::qp {
namespace {

using test::kkt_residuals;
using test::relative_difference;

QpResult solve_cold(const QpProblem& p) {
  ActiveSetSettings settings;
  settings.warm_start = false;
  return ActiveSetSolver(settings).solve(p);
}

// x and every multiplier agree to `tolerance` (relative to the size of each).
void expect_same_solution(const QpResult& a, const QpResult& b, double tolerance) {
  EXPECT_LT(relative_difference(a.x, b.x), tolerance);
  EXPECT_LT(relative_difference(a.y_eq, b.y_eq), tolerance);
  EXPECT_LT(relative_difference(a.y_in, b.y_in), tolerance);
  EXPECT_LT(relative_difference(a.y_x, b.y_x), tolerance);
}

std::vector<RecordedQp> optimal_recorded_problems() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(WBTUNE_SOURCE_DIR) + "/tests/qp/data"))
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  std::vector<RecordedQp> problems;
  for (const std::string& file : files) {
    RecordedQp recorded = load_qp(file);
    if (recorded.expected_status.value_or(QpStatus::Optimal) == QpStatus::Optimal) {
      recorded.note = std::filesystem::path(file).filename().string();
      problems.push_back(std::move(recorded));
    }
  }
  return problems;
}

TEST(QpDirectWarmStart, SameSolutionAsTheDualMethodOnRecordedProblems) {
  const std::vector<RecordedQp> problems = optimal_recorded_problems();
  ASSERT_GE(problems.size(), 5u);
  for (const RecordedQp& recorded : problems) {
    SCOPED_TRACE(recorded.note);
    const QpResult cold = solve_cold(recorded.problem);
    ASSERT_EQ(cold.status, QpStatus::Optimal) << cold.message;
    EXPECT_FALSE(cold.direct_warm_start);
    // The first solve finds the active set, the second (warm, no iteration) confirms it is
    // stable, and from then on the direct start is tried.
    ActiveSetSolver solver;
    ASSERT_EQ(solver.solve(recorded.problem).status, QpStatus::Optimal);
    ASSERT_EQ(solver.solve(recorded.problem).status, QpStatus::Optimal);
    const QpResult direct = solver.solve(recorded.problem);
    ASSERT_EQ(direct.status, QpStatus::Optimal) << direct.message;
    EXPECT_TRUE(direct.direct_warm_start);
    EXPECT_EQ(direct.iterations, 0);
    expect_same_solution(direct, cold, 1e-9);
    EXPECT_NEAR(direct.objective, cold.objective, 1e-12 * (1.0 + std::abs(cold.objective)));
    // The next control step: slightly different data, same active set.
    QpProblem next = recorded.problem;
    next.g *= 1.0 + 1e-6;
    next.b_eq *= 1.0 - 1e-6;
    const QpResult next_direct = solver.solve(next);
    ASSERT_EQ(next_direct.status, QpStatus::Optimal) << next_direct.message;
    EXPECT_TRUE(next_direct.direct_warm_start);
    expect_same_solution(next_direct, solve_cold(next), 1e-9);
  }
}

// A problem with active rows, bounds and equalities.
QpProblem seeded_problem(unsigned rng_seed) {
  std::mt19937_64 rng(rng_seed);
  RandomQpSpec spec;
  spec.variables = 30;
  spec.equalities = 4;
  spec.inequality_rows = 40;
  spec.bounded_variables = 10;
  spec.active = 10;
  return make_known_optimum_qp(spec, rng).problem;
}

int first_active_row(const QpResult& r) {
  for (Eigen::Index i = 0; i < r.y_in.size(); ++i)
    if (r.y_in[i] != 0.0) return static_cast<int>(i);
  return -1;
}

// A solver whose active set is the optimum of `seed` and stable, so that its next solve
// tries the direct start.
void seed_solver(ActiveSetSolver& solver, const QpProblem& seed) {
  ASSERT_EQ(solver.solve(seed).status, QpStatus::Optimal);
  ASSERT_EQ(solver.solve(seed).status, QpStatus::Optimal);
  const QpResult direct = solver.solve(seed);
  ASSERT_EQ(direct.status, QpStatus::Optimal);
  ASSERT_TRUE(direct.direct_warm_start);
}

// After `seed`, solving `next` must reject the direct start and still give the cold answer
// (its multipliers too, unless they are not unique: dependent active rows).
void expect_fallback(const QpProblem& seed, const QpProblem& next, bool unique_multipliers = true) {
  ActiveSetSolver solver;
  seed_solver(solver, seed);
  const QpResult warm = solver.solve(next);
  const QpResult cold = solve_cold(next);
  ASSERT_EQ(cold.status, QpStatus::Optimal) << cold.message;
  ASSERT_EQ(warm.status, QpStatus::Optimal) << warm.message;
  EXPECT_FALSE(warm.direct_warm_start);
  EXPECT_LT(kkt_residuals(next, warm).worst(), 1e-7);
  EXPECT_LT(relative_difference(warm.x, cold.x), 1e-9);
  if (!unique_multipliers) return;
  EXPECT_LT(relative_difference(warm.y_in, cold.y_in), 1e-8);
  EXPECT_LT(relative_difference(warm.y_x, cold.y_x), 1e-8);
}

TEST(QpDirectWarmStart, ConstraintThatMustBeReleasedFallsBack) {
  const QpProblem seed = seeded_problem(11);
  const QpResult first = ActiveSetSolver().solve(seed);
  const int row = first_active_row(first);
  ASSERT_GE(row, 0);
  // Stationarity H x + g + C' y = 0: adding 2 y_row C_row' to g keeps x a stationary point of
  // the old active set but flips that row's multiplier to -y_row, the wrong sign: the row
  // must be released.
  QpProblem next = seed;
  next.g += 2.0 * first.y_in[row] * next.C.row(row).transpose();
  expect_fallback(seed, next);
  const QpResult cold = solve_cold(next);
  // (The row may end up on its other side: a multiplier of the opposite sign, or zero.)
  EXPECT_LE(cold.y_in[row] * first.y_in[row], 0.0) << "the active side of row " << row << " should be released";
}

TEST(QpDirectWarmStart, NewlyViolatedConstraintFallsBack) {
  const QpProblem seed = seeded_problem(12);
  const QpResult first = ActiveSetSolver().solve(seed);
  // Tighten an inactive two-sided row past the old optimum, so the old active set's point violates it.
  QpProblem next = seed;
  const Eigen::VectorXd Cx = next.C * first.x;
  int row = -1;
  for (Eigen::Index i = 0; i < next.C.rows() && row < 0; ++i)
    if (first.y_in[i] == 0.0 && std::isfinite(next.c_upper[i])) row = static_cast<int>(i);
  ASSERT_GE(row, 0);
  next.c_upper[row] = Cx[row] - 0.05 * (1.0 + std::abs(Cx[row]));
  next.c_lower[row] = std::min(next.c_lower[row], next.c_upper[row] - 1.0);
  expect_fallback(seed, next);
  EXPECT_GT(solve_cold(next).y_in[row], 0.0) << "row " << row << " should be active on its upper side";
}

TEST(QpDirectWarmStart, WarmRowThatBecameDependentFallsBack) {
  const QpProblem seed = seeded_problem(13);
  const QpResult first = ActiveSetSolver().solve(seed);
  const int row = first_active_row(first);
  ASSERT_GE(row, 0);
  // Equality 0 becomes the active row itself (at the bound it met): the warm set now holds
  // the same normal twice.
  QpProblem next = seed;
  next.A_eq.row(0) = next.C.row(row);
  next.b_eq[0] = next.C.row(row).dot(first.x);
  expect_fallback(seed, next, /*unique_multipliers=*/false);
}

// After a solve that changed the active set the direct start is skipped once, and tried again
// once the set has held for one solve.
TEST(QpDirectWarmStart, SkippedOnceAfterTheActiveSetChanged) {
  const QpProblem seed = seeded_problem(15);
  const QpResult first = ActiveSetSolver().solve(seed);
  const int row = first_active_row(first);
  ASSERT_GE(row, 0);
  QpProblem moved = seed;
  moved.g += 2.0 * first.y_in[row] * moved.C.row(row).transpose();  // releases that row
  ActiveSetSolver solver;
  seed_solver(solver, seed);
  const QpResult changed = solver.solve(moved);  // tried, rejected: the set changes
  EXPECT_FALSE(changed.direct_warm_start);
  const QpResult confirm = solver.solve(moved);  // not tried; the dual method keeps the set
  EXPECT_FALSE(confirm.direct_warm_start);
  EXPECT_EQ(confirm.iterations, 0);
  const QpResult direct = solver.solve(moved);
  EXPECT_TRUE(direct.direct_warm_start);
  EXPECT_LT(relative_difference(direct.x, solve_cold(moved).x), 1e-9);
}

TEST(QpDirectWarmStart, DisabledWarmStartNeverTakesIt) {
  const QpProblem seed = seeded_problem(14);
  ActiveSetSettings settings;
  settings.warm_start = false;
  ActiveSetSolver solver(settings);
  ASSERT_EQ(solver.solve(seed).status, QpStatus::Optimal);
  const QpResult again = solver.solve(seed);
  EXPECT_FALSE(again.direct_warm_start);
  EXPECT_GT(again.iterations, 0);
}

}  // namespace
}  // namespace wbtune::qp
