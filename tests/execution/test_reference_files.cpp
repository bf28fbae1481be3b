// The reference a trial program is given: the sampled references are the very numbers wbtune's
// own controller follows, the JSON names what the log needs, and it reads back.
#include "execution_test_support.hpp"

#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/execution/external_executor.hpp"
#include "wbtune/record/json_fields.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace wbtune::execution {
namespace {

TEST(ReferenceFiles, TheSampledReferenceIsTheScoredTasksReferenceAtEveryControlStep) {
  const scenario::TrialRunner runner = testing::shipped_runner("obstacle_avoidance.yaml");
  const Eigen::VectorXd omega = runner.default_omega();
  const scenario::TrialReference reference = runner.reference(omega);
  // wbtune's own series log gives the reference each step used (6 significant digits).
  scenario::TrialLogFiles logs;
  logs.series_csv = testing::write_temp("reference_series.csv", "");
  runner.run(omega, logs);
  std::istringstream series(testing::read_text(logs.series_csv));
  std::istringstream sampled(reference_csv_text(reference));
  std::string series_line, sampled_line;
  std::getline(series, series_line);
  std::getline(sampled, sampled_line);
  EXPECT_EQ(sampled_line.substr(0, sampled_line.find(",", sampled_line.find(",") + 1)), "t," + reference.scored().name + "_x");
  int rows = 0;
  while (std::getline(series, series_line) && std::getline(sampled, sampled_line)) {
    double t, rx, ry, rz, st, sx, sy, sz;
    char c;
    std::istringstream(series_line) >> t >> c >> rx >> c >> ry >> c >> rz;
    std::istringstream(sampled_line) >> st >> c >> sx >> c >> sy >> c >> sz;
    ASSERT_NEAR(st, t, 1e-9) << "row " << rows;
    EXPECT_NEAR(sx, rx, 5e-6 * (1 + std::abs(rx))) << "row " << rows;
    EXPECT_NEAR(sy, ry, 5e-6 * (1 + std::abs(ry))) << "row " << rows;
    EXPECT_NEAR(sz, rz, 5e-6 * (1 + std::abs(rz))) << "row " << rows;
    ++rows;
  }
  EXPECT_GT(rows, 500);
}

TEST(ReferenceFiles, TheJsonNamesTheTrialTheLogAndTheColumnsAndReadsBack) {
  const scenario::TrialRunner runner = testing::shipped_runner("heavy_weight.yaml");
  const Eigen::VectorXd omega = runner.default_omega();
  const scenario::TrialReference reference = runner.reference(omega);
  const std::string dir = testing::temp_dir("reference_json");
  std::filesystem::create_directories(dir);
  const TrialRequest request = make_trial_request(runner, omega, 4, dir + "/trial_0004");
  const TrialFiles& files = request.files;
  const std::string id = trial_id(4, omega);
  EXPECT_EQ(request.trial_id, id);
  const nlohmann::json j = nlohmann::json::parse(testing::read_text(files.reference_json));
  EXPECT_EQ(j["trial_id"], id);
  EXPECT_EQ(j["omega"]["values"].size(), static_cast<std::size_t>(omega.size()));
  EXPECT_EQ(j["log"]["path"], files.log);
  const auto required = j["log"]["required_columns"].get<std::vector<std::string>>();
  EXPECT_EQ(required.front(), "t");
  EXPECT_EQ(required.size(), 4 + reference.torque_joints.size() + (reference.goal_task().name == reference.scored().name ? 0 : 3));
  EXPECT_TRUE(j["termination"]["floating_base"].get<bool>());
  EXPECT_EQ(j["tasks"].size(), reference.driven.size());
  const ReferenceHeader header = read_reference_header(files.reference_json);
  EXPECT_EQ(header.trial, 4);
  EXPECT_EQ(header.trial_id, id);
  EXPECT_EQ(header.omega, omega);  // to the bit
  EXPECT_EQ(header.log, files.log);
  // Another omega, another id; the same omega, the same id.
  EXPECT_NE(trial_id(4, omega * 1.0000001), id);
  EXPECT_EQ(trial_id(4, omega), id);
}

TEST(ReferenceFiles, AFileThatIsNoReferenceIsRefusedNamingIt) {
  const std::string path = testing::write_temp("not_a_reference.json", R"({"format": "something else", "version": 1})");
  try {
    read_reference_header(path);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": not a wbtune trial reference"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wbtune::execution
