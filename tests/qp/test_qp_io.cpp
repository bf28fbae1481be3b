// JSON recording of QPs: exact round trip (including infinities and NaN) and errors that
// name the file and field.
#include "wbtune/qp/qp_io.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/qp/random_qp.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <limits>

namespace wbtune::qp {
namespace {

using ::testing::HasSubstr;

// Bitwise-equal values, with NaN equal to NaN.
bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a.data()[i], y = b.data()[i];
    if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
  }
  return true;
}

QpProblem sample_problem() {
  std::mt19937_64 rng(42);
  RandomQpSpec spec;
  spec.variables = 9;
  spec.equalities = 2;
  spec.inequality_rows = 7;
  spec.bounded_variables = 4;  // the others have infinite bounds
  spec.active = 3;
  QpProblem p = make_known_optimum_qp(spec, rng).problem;
  p.g[0] = 1.0 / 3.0;  // needs all 17 digits
  p.c_upper[2] = std::numeric_limits<double>::quiet_NaN();
  return p;
}

TEST(QpIo, RoundTripIsExact) {
  const QpProblem p = sample_problem();
  const RecordedQp back = qp_from_json_string(qp_to_json_string({p, "a note", QpStatus::Infeasible}), "text");
  EXPECT_EQ(back.note, "a note");
  ASSERT_TRUE(back.expected_status.has_value());
  EXPECT_EQ(*back.expected_status, QpStatus::Infeasible);
  EXPECT_TRUE(same(back.problem.H, p.H));
  EXPECT_TRUE(same(back.problem.g, p.g));
  EXPECT_TRUE(same(back.problem.A_eq, p.A_eq));
  EXPECT_TRUE(same(back.problem.b_eq, p.b_eq));
  EXPECT_TRUE(same(back.problem.C, p.C));
  EXPECT_TRUE(same(back.problem.c_lower, p.c_lower));
  EXPECT_TRUE(same(back.problem.c_upper, p.c_upper));
  EXPECT_TRUE(same(back.problem.x_lower, p.x_lower));
  EXPECT_TRUE(same(back.problem.x_upper, p.x_upper));
}

TEST(QpIo, FileRoundTripAndEmptyParts) {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(3, 3);
  p.g = Eigen::Vector3d(1, 2, 3);
  const std::string path = (std::filesystem::temp_directory_path() / "wbtune_test_qp_io.json").string();
  save_qp(path, p);
  const RecordedQp back = load_qp(path);
  std::remove(path.c_str());
  EXPECT_FALSE(back.expected_status.has_value());
  EXPECT_TRUE(same(back.problem.H, p.H));
  EXPECT_EQ(back.problem.A_eq.rows(), 0);
  EXPECT_EQ(back.problem.C.rows(), 0);
  EXPECT_EQ(back.problem.x_lower.size(), 0);
}

void expect_error(const std::string& text, const std::string& expected) {
  try {
    qp_from_json_string(text, "bad.json");
    ADD_FAILURE() << "no error for " << text;
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.json"));
    EXPECT_THAT(e.what(), HasSubstr(expected));
  }
}

TEST(QpIo, MalformedInputIsReported) {
  const std::string head = R"({"format": "wbtune-qp-1", "H": [[1, 0], [0, 1]], )";
  expect_error("{", "not valid JSON");
  expect_error(R"({"format": "other"})", "\"format\"");
  expect_error(head + R"("A_eq": [], "b_eq": [], "C": [], "c_lower": [], "c_upper": []})", "field \"g\": missing");
  expect_error(head + R"("g": [1, 2], "A_eq": [[1]], "b_eq": [0], "C": [], "c_lower": [], "c_upper": []})",
               "field \"A_eq[0]\": expected a row of 2 numbers");
  expect_error(head + R"("g": [1, "x"], "A_eq": [], "b_eq": [], "C": [], "c_lower": [], "c_upper": []})",
               "field \"g[1]\"");
  expect_error(head + R"("g": [1, 2], "A_eq": [], "b_eq": [], "C": [], "c_lower": [], "c_upper": [],)"
                      R"( "expected_status": "Fine"})",
               "expected_status");
  EXPECT_THROW(load_qp("/nonexistent/dir/qp.json"), Error);
}

}  // namespace
}  // namespace wbtune::qp
