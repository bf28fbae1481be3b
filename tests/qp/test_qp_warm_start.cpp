// Warm start: on a slowly changing sequence the answers equal cold solves while the
// iteration counts drop; a stale or mismatched warm start never changes the answer.
#include "qp_test_support.hpp"

#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include <limits>
#include <set>
#include <vector>

namespace wbtune::qp {
namespace {

using test::kkt_residuals;
using test::relative_difference;

ActiveSetSettings cold_settings() {
  ActiveSetSettings s;
  s.warm_start = false;
  return s;
}

// The set of constraints with a nonzero multiplier, as a signature of the active set.
std::vector<int> active_signature(const QpResult& r) {
  std::vector<int> signature;
  for (Eigen::Index i = 0; i < r.y_in.size(); ++i)
    if (r.y_in[i] != 0.0) signature.push_back(static_cast<int>(r.y_in[i] > 0 ? 2 * i + 1 : 2 * i));
  for (Eigen::Index i = 0; i < r.y_x.size(); ++i)
    if (r.y_x[i] != 0.0) signature.push_back(static_cast<int>(1000000 + (r.y_x[i] > 0 ? 2 * i + 1 : 2 * i)));
  return signature;
}

TEST(QpWarmStart, SlowlyVaryingSequenceSameAnswersFewerIterations) {
  std::mt19937_64 rng(2016);
  const KnownOptimumQp base = make_known_optimum_qp(test::many_active_spec(), rng);
  const std::vector<QpProblem> sequence = make_slowly_varying_sequence(base.problem, 60, 0.3, 0.02, 0.05, rng);
  ActiveSetSolver warm, cold(cold_settings());
  long warm_iterations = 0, cold_iterations = 0;
  std::set<std::vector<int>> active_sets;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k));
    const QpResult w = warm.solve(sequence[k]);
    const QpResult c = cold.solve(sequence[k]);
    ASSERT_EQ(w.status, QpStatus::Optimal) << w.message;
    ASSERT_EQ(c.status, QpStatus::Optimal) << c.message;
    EXPECT_LT(relative_difference(w.x, c.x), 1e-8);
    EXPECT_NEAR(w.objective, c.objective, 1e-9 * (1.0 + std::abs(c.objective)));
    EXPECT_LT(kkt_residuals(sequence[k], w).worst(), 1e-7);
    if (k > 0) warm_iterations += w.iterations;  // the first warm solve is a cold one
    if (k > 0) cold_iterations += c.iterations;
    active_sets.insert(active_signature(c));
  }
  // The sequence really moves the active set, so the warm start has something to track.
  EXPECT_GT(active_sets.size(), 3u);
  EXPECT_LT(warm_iterations * 4, cold_iterations) << "warm " << warm_iterations << " cold " << cold_iterations;
  std::cout << "iterations over the sequence: warm " << warm_iterations << ", cold " << cold_iterations << "; "
            << active_sets.size() << " distinct active sets\n";
}

TEST(QpWarmStart, ResolvingTheSameProblemTakesNoIterations) {
  std::mt19937_64 rng(1);
  const KnownOptimumQp known = make_known_optimum_qp(test::many_active_spec(), rng);
  ActiveSetSolver solver;
  const QpResult first = solver.solve(known.problem);
  ASSERT_EQ(first.status, QpStatus::Optimal);
  EXPECT_GE(first.iterations, test::many_active_spec().active);
  const QpResult second = solver.solve(known.problem);
  ASSERT_EQ(second.status, QpStatus::Optimal);
  EXPECT_EQ(second.iterations, 0);
  EXPECT_LT(relative_difference(second.x, first.x), 1e-10);
  solver.clear_warm_start();
  EXPECT_EQ(solver.solve(known.problem).iterations, first.iterations);
}

TEST(QpWarmStart, StaleActiveSetOfAnUnrelatedProblemStillGivesTheOptimum) {
  std::mt19937_64 rng(77);
  const KnownOptimumQp a = make_known_optimum_qp(test::many_active_spec(), rng);
  const KnownOptimumQp b = make_known_optimum_qp(test::many_active_spec(), rng);  // same sizes, other data
  ActiveSetSolver solver;
  ASSERT_EQ(solver.solve(a.problem).status, QpStatus::Optimal);
  const QpResult r = solver.solve(b.problem);
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_LT(relative_difference(r.x, b.x), 1e-7);
  EXPECT_LT(kkt_residuals(b.problem, r).worst(), 1e-7);
}

TEST(QpWarmStart, PreviouslyActiveBoundRemovedOrDimensionsChanged) {
  std::mt19937_64 rng(31);
  RandomQpSpec spec;
  spec.variables = 12;
  spec.equalities = 2;
  spec.inequality_rows = 6;
  spec.bounded_variables = 12;
  spec.active = 6;
  const KnownOptimumQp known = make_known_optimum_qp(spec, rng);
  ActiveSetSolver solver;
  const QpResult first = solver.solve(known.problem);
  ASSERT_EQ(first.status, QpStatus::Optimal);
  // Remove every bound that was active: same dimensions, those warm-start entries are gone.
  QpProblem relaxed = known.problem;
  for (int j = 0; j < 12; ++j)
    if (first.y_x[j] != 0.0) {
      relaxed.x_lower[j] = -std::numeric_limits<double>::infinity();
      relaxed.x_upper[j] = std::numeric_limits<double>::infinity();
    }
  const QpResult warm = solver.solve(relaxed);
  const QpResult cold = ActiveSetSolver(cold_settings()).solve(relaxed);
  ASSERT_EQ(warm.status, QpStatus::Optimal) << warm.message;
  ASSERT_EQ(cold.status, QpStatus::Optimal) << cold.message;
  EXPECT_LT(relative_difference(warm.x, cold.x), 1e-9);
  // A problem of other dimensions ignores the stored active set.
  spec.variables = 14;
  const KnownOptimumQp other = make_known_optimum_qp(spec, rng);
  const QpResult r = solver.solve(other.problem);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_LT(relative_difference(r.x, other.x), 1e-7);
}

}  // namespace
}  // namespace wbtune::qp
