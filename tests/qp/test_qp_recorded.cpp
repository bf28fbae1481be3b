// Every recorded QP in tests/qp/data/*.json (see the README there) is solved and checked:
// the recorded status if there is one, else KKT conditions, agreement with ALGLIB, and a
// warm re-solve.
#include "qp_test_support.hpp"

#include "wbtune/qp/active_set_solver.hpp"
#include "wbtune/qp/qp_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

namespace wbtune::qp {
namespace {

std::vector<std::string> recorded_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(WBTUNE_SOURCE_DIR) + "/tests/qp/data"))
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(QpRecorded, EveryRecordedProblemSolves) {
  const std::vector<std::string> files = recorded_files();
  ASSERT_GE(files.size(), 2u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const RecordedQp recorded = load_qp(file);
    ActiveSetSolver solver;
    const QpResult r = solver.solve(recorded.problem);
    const QpStatus expected = recorded.expected_status.value_or(QpStatus::Optimal);
    ASSERT_EQ(r.status, expected) << r.message;
    EXPECT_TRUE(r.x.allFinite());
    if (r.status != QpStatus::Optimal) continue;
    EXPECT_LT(test::kkt_residuals(recorded.problem, r).worst(), 1e-7);
    const auto reference = test::alglib_solution(recorded.problem);
    ASSERT_TRUE(reference.has_value());
    // The controller's H spans about ten orders of magnitude (regularisation 1e-9), which
    // limits what the interior-point reference resolves in x; the objective is sharp.
    const double f = r.objective, f_ref = test::objective(recorded.problem, *reference);
    EXPECT_LE(f, f_ref + 1e-6 * (1.0 + std::abs(f_ref)));
    EXPECT_NEAR(f, f_ref, 1e-6 * (1.0 + std::abs(f_ref)));
    const QpResult again = solver.solve(recorded.problem);
    ASSERT_EQ(again.status, QpStatus::Optimal);
    EXPECT_EQ(again.iterations, 0);
    EXPECT_LT(test::relative_difference(again.x, r.x), 1e-9);
  }
}

}  // namespace
}  // namespace wbtune::qp
