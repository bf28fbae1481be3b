// The texts a batch's trial travels in (optim/trial_item.hpp): an item and a result read back
// what was written, the outcome bit for bit (NaN, infinities, -0, subnormals, the last digit of
// 0.1 + 0.2), their JSON form is the one documented, and the readers are strict: anything else
// is an Error naming where the text came from and the field.
#include "../common/expect_error.hpp"
#include "wbtune/optim/trial_item.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace wbtune::optim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

scenario::TrialOutcome awkward_outcome() {
  scenario::TrialOutcome o;
  o.omega = Eigen::Vector3d(0.1 + 0.2, -0.0, std::numeric_limits<double>::denorm_min());
  o.sums = {123456, 2.5, 1.0 / 3.0, kNaN, kInf, -kInf, std::numeric_limits<double>::max(), 1e-300, 7.0, 0.0};
  o.success = true;
  o.goal_error = std::nextafter(1.0, 2.0);
  o.goal = Eigen::Vector3d(0.3, -0.1, kNaN);
  o.fell = true;
  o.failure = "fallen: \"base\" below 0.5 m\nand a second line";
  o.sim_time = 4.0;
  o.wall_time = 0.123456789012345678;
  o.degraded_steps = 17;
  return o;
}

void expect_same_outcome(const scenario::TrialOutcome& a, const scenario::TrialOutcome& b) {
  ASSERT_EQ(a.omega.size(), b.omega.size());
  for (Eigen::Index i = 0; i < a.omega.size(); ++i) EXPECT_TRUE(same_bits(a.omega(i), b.omega(i))) << "omega " << i;
  const double sa[] = {a.sums.duration, a.sums.tracking, a.sums.goal, a.sums.energy, a.sums.tracking_dt,
                       a.sums.goal_dt, a.sums.energy_dt, a.sums.max_energy, a.sums.min_goal_error_sq};
  const double sb[] = {b.sums.duration, b.sums.tracking, b.sums.goal, b.sums.energy, b.sums.tracking_dt,
                       b.sums.goal_dt, b.sums.energy_dt, b.sums.max_energy, b.sums.min_goal_error_sq};
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(same_bits(sa[i], sb[i])) << "sums " << i + 1 << ": " << sa[i] << " vs " << sb[i];
  EXPECT_EQ(a.sums.steps, b.sums.steps);
  EXPECT_EQ(a.success, b.success);
  EXPECT_TRUE(same_bits(a.goal_error, b.goal_error));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(a.goal(i), b.goal(i))) << "goal " << i;
  EXPECT_EQ(a.fell, b.fell);
  EXPECT_EQ(a.failure, b.failure);
  EXPECT_TRUE(same_bits(a.sim_time, b.sim_time));
  EXPECT_TRUE(same_bits(a.wall_time, b.wall_time));
  EXPECT_EQ(a.degraded_steps, b.degraded_steps);
}

TEST(TrialItem, IsWrittenAsDocumentedAndReadsBack) {
  const TrialItem item{3, {0.5, -1.25}, "/r/out dir", false};
  const std::string text = to_text(item);
  EXPECT_EQ(text, R"({"dir":"/r/out dir","inline_logs":false,"omega":[0.5,-1.25],"trial":3})");
  const TrialItem back = trial_item_from_text(text, "item");
  EXPECT_EQ(back.trial, 3);
  EXPECT_EQ(back.omega, item.omega);
  EXPECT_EQ(back.dir, item.dir);
  EXPECT_FALSE(back.inline_logs);
}

TEST(TrialItem, OmegaReadsBackBitForBit) {
  const TrialItem item{1000000, {0.1 + 0.2, 1.0 / 3.0, -0.0, std::numeric_limits<double>::denorm_min(), -1e308}, "", true};
  const TrialItem back = trial_item_from_text(to_text(item), "item");
  ASSERT_EQ(back.omega.size(), item.omega.size());
  for (std::size_t i = 0; i < item.omega.size(); ++i) EXPECT_TRUE(same_bits(back.omega[i], item.omega[i])) << i;
  EXPECT_EQ(back.trial, 1000000);
  EXPECT_TRUE(back.inline_logs);
}

TEST(TrialItemResult, OutcomeReadsBackBitForBitWithItsInlineLogs) {
  TrialItemResult result;
  result.outcome = awkward_outcome();
  result.logs = InlineLogs{"t,x\n0,0.1\n", "t,q0\n0,1e-05\n"};
  const TrialItemResult back = trial_item_result_from_text(to_text(result), "result");
  EXPECT_FALSE(back.interrupted);
  expect_same_outcome(result.outcome, back.outcome);
  ASSERT_TRUE(back.logs.has_value());
  EXPECT_EQ(back.logs->csv, result.logs->csv);
  EXPECT_EQ(back.logs->qpos_csv, result.logs->qpos_csv);
}

TEST(TrialItemResult, NumbersThatJsonLacksTravelAsText) {
  TrialItemResult result;
  result.outcome = awkward_outcome();
  const std::string text = to_text(result);
  EXPECT_THAT(text, AllOf(HasSubstr(R"("sums":[123456,2.5,0.3333333333333333,"nan","inf","-inf",1.7976931348623157e+308,1e-300,7.0,0.0])"),
                          HasSubstr(R"("goal":[0.3,-0.1,"nan"])"), HasSubstr(R"("omega":[0.30000000000000004,-0.0,5e-324])")));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("csv")));
  const TrialItemResult back = trial_item_result_from_text(text, "result");
  EXPECT_FALSE(back.logs.has_value());
  expect_same_outcome(result.outcome, back.outcome);
}

TEST(TrialItemResult, InterruptedIsAllItSays) {
  TrialItemResult result;
  result.interrupted = true;
  result.outcome = awkward_outcome();  // not sent: an interrupted trial has no outcome
  EXPECT_EQ(to_text(result), R"({"interrupted":true})");
  const TrialItemResult back = trial_item_result_from_text(to_text(result), "result");
  EXPECT_TRUE(back.interrupted);
  EXPECT_FALSE(back.logs.has_value());
}

// A result text with one field of the outcome replaced.
std::string with_outcome_field(const std::string& key, const std::string& value) {
  TrialItemResult result;
  result.outcome = awkward_outcome();
  std::string text = to_text(result);
  const std::size_t at = text.find("\"" + key + "\":");
  const std::size_t start = at + key.size() + 3;
  std::size_t end = start;
  for (int depth = 0; depth > 0 || (text[end] != ',' && text[end] != '}'); ++end) {
    if (text[end] == '[') ++depth;
    if (text[end] == ']') --depth;
  }
  return text.substr(0, start) + value + text.substr(end);
}

TEST(TrialItemResult, ReaderNamesWhereAndTheField) {
  const std::string where = "the result of trial 7 from its worker";
  const auto error = [&](const std::string& text) { return error_of([&] { trial_item_result_from_text(text, where); }); };
  EXPECT_THAT(error("{\"outcome\": "), AllOf(HasSubstr(where + ": not JSON")));
  EXPECT_THAT(error("[1]"), HasSubstr(where + ": the top level must be a JSON object"));
  EXPECT_THAT(error("{}"), HasSubstr(where + ": missing field 'outcome'"));
  EXPECT_THAT(error(with_outcome_field("sums", "[1,2]")), HasSubstr("field 'outcome.sums' must be an array of 10 elements, got [1,2]"));
  EXPECT_THAT(error(with_outcome_field("sums", "[1.5,0,0,0,0,0,0,0,0,0]")),
              HasSubstr("field 'outcome.sums[0]' (steps) must be a whole number"));
  EXPECT_THAT(error(with_outcome_field("sums", "[1,0,0,\"NaN\",0,0,0,0,0,0]")),
              HasSubstr("field 'outcome.sums[3]' must be a number or \"nan\", \"inf\" or \"-inf\", got \"NaN\""));
  EXPECT_THAT(error(with_outcome_field("goal_error", "null")), HasSubstr("field 'outcome.goal_error' must be a number"));
  EXPECT_THAT(error(with_outcome_field("goal", "[1,2]")), HasSubstr("field 'outcome.goal' must be an array of 3 elements"));
  EXPECT_THAT(error(with_outcome_field("fell", "1")), HasSubstr("field 'outcome.fell' must be true or false, got 1"));
  EXPECT_THAT(error(with_outcome_field("degraded_steps", "2.5")), HasSubstr("field 'outcome.degraded_steps' must be an integer"));
  EXPECT_THAT(error(with_outcome_field("failure", "\"x\",\"extra\":1")), HasSubstr(where + ": unknown field 'outcome.extra'"));
  EXPECT_THAT(error(R"({"interrupted":true,"outcome":{}})"), HasSubstr(where + ": holds both 'outcome' and 'interrupted'"));
  EXPECT_THAT(error(R"({"interrupted":false})"), HasSubstr(where + ": field 'interrupted' must be true"));
  EXPECT_THAT(error(R"({"interrupted":true,"csv":""})"), HasSubstr(where + ": unknown field 'csv'"));
  TrialItemResult only_csv;
  only_csv.outcome = awkward_outcome();
  only_csv.logs = InlineLogs{"a", "b"};
  std::string text = to_text(only_csv);
  text.replace(text.find(",\"qpos_csv\":\"b\""), std::string(",\"qpos_csv\":\"b\"").size(), "");
  EXPECT_THAT(error(text), HasSubstr(where + ": missing field 'qpos_csv'"));
}

TEST(TrialItem, ReaderNamesWhereAndTheField) {
  const auto error = [](const std::string& text) { return error_of([&] { trial_item_from_text(text, "a trial item"); }); };
  EXPECT_THAT(error("not json"), HasSubstr("a trial item: not JSON"));
  EXPECT_THAT(error(R"({"dir":"","inline_logs":false,"omega":[null],"trial":1})"),
              HasSubstr("a trial item: field 'omega' must be an array of finite numbers"));
  EXPECT_THAT(error(R"({"dir":"","inline_logs":false,"omega":[],"trial":"1"})"),
              HasSubstr("a trial item: field 'trial' must be an integer"));
  EXPECT_THAT(error(R"({"inline_logs":false,"omega":[],"trial":1})"), HasSubstr("a trial item: missing field 'dir'"));
  EXPECT_THAT(error(R"({"dir":"","inline_logs":false,"omega":[],"trial":1,"index":1})"), HasSubstr("a trial item: unknown field 'index'"));
  // A non-finite omega is written as null (JSON has no NaN) and refused on reading.
  EXPECT_THAT(error(to_text(TrialItem{0, {kNaN}, "", false})), HasSubstr("field 'omega' must be an array of finite numbers"));
}

}  // namespace
}  // namespace wbtune::optim
