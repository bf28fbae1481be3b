// The one trials.jsonl record (record/trial_record.hpp): what it writes byte for byte, that it
// reads back what it wrote, that a missing or mistyped field is an error naming the field, the
// line and the file, and that a line of an older log, without the fields logged later, reads
// with their fallbacks.
#include "wbtune/common/error.hpp"
#include "wbtune/record/trial_record.hpp"

#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace wbtune::record {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

TrialRecord sample() {
  TrialRecord r;
  r.trial = 3;
  r.omega = {0.1, 1.5};
  r.omega_names = {"z'", "t'"};
  r.cost = {0.25, 0.5, 0.125, 2.0, 1.0, 1.0};
  r.success = false;
  r.goal_error_m = 0.1;
  r.closest_goal_error_m = 0.05;
  r.goal_m = std::array<double, 3>{0.3, -0.1, 0.9};
  r.fell = true;
  r.failure = "fell";
  r.degraded_control_steps = 2;
  r.sim_s = 1.5;
  r.rollout_wall_s = 0.25;
  r.bo_update_s = 0.5;
  r.cost_scalings.first_trial_total = 2.0;
  return r;
}

// A trials.jsonl line as `wbtune optimize` writes it (keys sorted, unknown numbers null).
const std::string kLine =
    R"({"bo_update_s":0.5,"closest_goal_error_m":0.05,"confidence":null,"cost":{"energy":0.125,"goal":0.5,"j_T":2.0,)"
    R"("j_T_normalised":1.0,"objective":1.0,"tracking":0.25},"cost_scalings":{"first_trial_max_energy":null,)"
    R"("first_trial_total":2.0},"degraded_control_steps":2,"failure":"fell","fell":true,"goal_error_m":0.1,)"
    R"("goal_m":[0.3,-0.1,0.9],"omega":[0.1,1.5],"omega_names":["z'","t'"],"replay":false,"rollout_wall_s":0.25,)"
    R"("sim_s":1.5,"success":false,"trial":3})";

fs::path write_log(const std::string& name, const std::vector<std::string>& lines) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune_trial_record_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream out(dir / "trials.jsonl");
  for (const std::string& line : lines) out << line << "\n";
  return dir / "trials.jsonl";
}

std::string error_of(const fs::path& file) {
  try {
    read_trial_log(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrialRecord, WritesTheFormatOfTrialsJsonl) { EXPECT_EQ(to_json(sample()).dump(), kLine); }

TEST(TrialRecord, RoundTripsThroughItsJsonForm) {
  const TrialRecord back = from_json(nlohmann::json::parse(kLine), "line");
  EXPECT_EQ(to_json(back), to_json(sample()));
  EXPECT_EQ(back.failure.value_or(""), "fell");
  EXPECT_FALSE(back.confidence.has_value());
  EXPECT_FALSE(back.cost_scalings.first_trial_max_energy.has_value());
  EXPECT_DOUBLE_EQ(back.cost.objective, 1.0);
  // A number that is not finite is written as null and reads back as unknown.
  TrialRecord r = sample();
  r.cost.j_T.reset();
  r.failure.reset();
  EXPECT_EQ(to_json(from_json(nlohmann::json::parse(to_json(r).dump()), "line")), to_json(r));
}

TEST(TrialRecord, ReadsEveryLineOfALogWithItsLineNumber) {
  nlohmann::json second = nlohmann::json::parse(kLine);
  second["trial"] = 4;
  const TrialLogFile log = read_trial_log(write_log("lines", {kLine, "", second.dump()}));
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[1].trial, 4);
  EXPECT_EQ(log.lines[0], kLine);
  EXPECT_EQ(log.line_numbers, (std::vector<int>{1, 3}));
  EXPECT_FALSE(log.dropped.has_value());
}

TEST(TrialRecord, AMissingFieldNamesTheFieldTheLineAndTheFile) {
  nlohmann::json bad = nlohmann::json::parse(kLine);
  bad["cost"].erase("objective");
  const fs::path file = write_log("missing", {kLine, bad.dump(), kLine});
  EXPECT_THAT(error_of(file), AllOf(HasSubstr(file.string() + ":2"), HasSubstr("missing field 'cost.objective'")));
  for (const char* field : {"success", "sim_s", "failure", "confidence", "omega_names", "cost_scalings"}) {
    nlohmann::json without = nlohmann::json::parse(kLine);
    without.erase(field);
    std::string quoted(1, '\'');
    quoted.append(field).push_back('\'');
    EXPECT_THAT(error_of(write_log("missing_field", {without.dump()})), AllOf(HasSubstr("trials.jsonl:1"), HasSubstr(quoted)))
        << field;
  }
}

TEST(TrialRecord, AWrongTypeNamesTheFieldAndWhatWasExpected) {
  nlohmann::json bad = nlohmann::json::parse(kLine);
  bad["success"] = "yes";
  EXPECT_THAT(error_of(write_log("type", {kLine, kLine, bad.dump()})),
              AllOf(HasSubstr("trials.jsonl:3"), HasSubstr("'success'"), HasSubstr("true or false")));
  bad = nlohmann::json::parse(kLine);
  bad["trial"] = -1;
  EXPECT_THAT(error_of(write_log("range", {bad.dump()})), AllOf(HasSubstr("trials.jsonl:1"), HasSubstr("'trial'")));
  bad = nlohmann::json::parse(kLine);
  bad["goal_m"] = {1.0, 2.0};
  EXPECT_THAT(error_of(write_log("goal", {bad.dump()})), AllOf(HasSubstr("'goal_m'"), HasSubstr("expected 3")));
}

TEST(TrialRecord, AnOlderLogWithoutTheFieldsLoggedLaterReadsWithTheirFallbacks) {
  nlohmann::json old = nlohmann::json::parse(kLine);
  old.erase("closest_goal_error_m");
  old.erase("goal_m");
  const TrialLogFile log = read_trial_log(write_log("old", {old.dump()}));
  ASSERT_EQ(log.records.size(), 1u);
  EXPECT_FALSE(log.records[0].closest_goal_error_m.has_value());
  EXPECT_FALSE(log.records[0].goal_m.has_value());
  EXPECT_DOUBLE_EQ(log.records[0].goal_error_m.value(), 0.1);
}

// A trial of a --parallel run names its batch; one run alone has no such field.
TEST(TrialRecord, TheBatchIsWrittenOnlyForParallelRunsAndReadBack) {
  EXPECT_FALSE(nlohmann::json::parse(kLine).contains("batch"));
  EXPECT_FALSE(from_json(nlohmann::json::parse(kLine), "line").batch.has_value());
  TrialRecord r = sample();
  r.batch = 2;
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j.at("batch"), 2);
  EXPECT_EQ(from_json(j, "line").batch, 2);
  nlohmann::json bad = j;
  bad["batch"] = -1;
  EXPECT_THAT(error_of(write_log("batch", {bad.dump()})), AllOf(HasSubstr("trials.jsonl:1"), HasSubstr("'batch'")));
  bad["batch"] = "first";
  EXPECT_THAT(error_of(write_log("batch_type", {bad.dump()})), HasSubstr("'batch'"));
}

TEST(TrialRecord, TheFailurePredictionIsWrittenOnlyForTrialsChosenWithAClassifier) {
  EXPECT_FALSE(nlohmann::json::parse(kLine).contains("predicted_failure_probability"));
  EXPECT_FALSE(nlohmann::json::parse(kLine).contains("safety_bound_met"));
  TrialRecord r = sample();
  r.predicted_failure_probability = 0.375;
  r.safety_bound_met = false;
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j.at("predicted_failure_probability"), 0.375);
  EXPECT_EQ(j.at("safety_bound_met"), false);
  const TrialRecord back = from_json(j, "line");
  EXPECT_EQ(back.predicted_failure_probability, 0.375);
  EXPECT_EQ(back.safety_bound_met, false);
  nlohmann::json bad = j;
  bad["safety_bound_met"] = "no";
  EXPECT_THAT(error_of(write_log("safety_type", {bad.dump()})), AllOf(HasSubstr("trials.jsonl:1"), HasSubstr("'safety_bound_met'")));
}

TEST(TrialRecord, AHalfWrittenLastLineIsDroppedAnyOtherBadLineIsAnError) {
  const std::string half = kLine.substr(0, kLine.size() / 2);
  const TrialLogFile log = read_trial_log(write_log("half", {kLine, half}));
  EXPECT_EQ(log.records.size(), 1u);
  ASSERT_TRUE(log.dropped.has_value());
  EXPECT_THAT(*log.dropped, AllOf(HasSubstr("trials.jsonl:2"), HasSubstr("skipped")));
  EXPECT_THAT(error_of(write_log("half_middle", {half, kLine})), AllOf(HasSubstr("trials.jsonl:1"), HasSubstr("malformed JSON")));
}

TEST(TrialRecord, ANamedPipeIsRefusedWithoutOpeningIt) {
  const fs::path file = write_log("fifo", {});
  fs::remove(file);
  ASSERT_EQ(mkfifo(file.c_str(), 0600), 0);
  EXPECT_THAT(error_of(file), HasSubstr("not a regular file"));
  EXPECT_THAT(error_of(file.parent_path() / "absent.jsonl"), HasSubstr("not found"));
}

}  // namespace
}  // namespace wbtune::record
