// A trial program's log read back: scored to the bit as wbtune's own rollout scored the same
// steps, and the bad-log corpus, each refused with the file, line, column and value.
#include "execution_test_support.hpp"

#include "wbtune/scenario/executed_trial.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <vector>

namespace wbtune::execution {
namespace {

using testing::PlayedTrial;

void expect_same_outcome(const scenario::TrialOutcome& scored, const scenario::TrialOutcome& rollout) {
  EXPECT_EQ(scored.sums.steps, rollout.sums.steps);
  EXPECT_EQ(scored.sums.duration, rollout.sums.duration);
  EXPECT_EQ(scored.sums.tracking, rollout.sums.tracking);
  EXPECT_EQ(scored.sums.goal, rollout.sums.goal);
  EXPECT_EQ(scored.sums.energy, rollout.sums.energy);
  EXPECT_EQ(scored.sums.tracking_dt, rollout.sums.tracking_dt);
  EXPECT_EQ(scored.sums.goal_dt, rollout.sums.goal_dt);
  EXPECT_EQ(scored.sums.energy_dt, rollout.sums.energy_dt);
  EXPECT_EQ(scored.sums.max_energy, rollout.sums.max_energy);
  EXPECT_EQ(scored.sums.min_goal_error_sq, rollout.sums.min_goal_error_sq);
  EXPECT_EQ(scored.goal_error, rollout.goal_error);
  EXPECT_EQ(scored.success, rollout.success);
  EXPECT_EQ(scored.fell, rollout.fell);
  EXPECT_EQ(scored.degraded_steps, rollout.degraded_steps);
  EXPECT_EQ(scored.sim_time, rollout.sim_time);
  EXPECT_EQ(scored.failure.empty(), rollout.failure.empty()) << scored.failure << " | " << rollout.failure;
  EXPECT_EQ(scored.failure.substr(0, 11), rollout.failure.substr(0, 11));
}

class ExecutedObstacleTrial : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runner_ = std::make_unique<scenario::TrialRunner>(testing::shipped_runner("obstacle_avoidance.yaml"));
    omega_ = Eigen::Vector2d(0.1875, 0.5029);  // reaches the goal (measured with optimize)
    played_ = testing::play(*runner_, omega_, "obstacle_success");
    reference_ = std::make_unique<scenario::TrialReference>(runner_->reference(omega_));
  }
  static void TearDownTestSuite() {
    runner_.reset();
    reference_.reset();
  }

  static scenario::TrialOutcome score(const std::string& text) {
    const scenario::ExecutedTrial log = scenario::parse_executed_trial(text, "log.csv", *reference_, played_.id);
    return scenario::score_executed_trial(runner_->scenario(), *reference_, log, "log.csv");
  }
  // The refusal of `text`, which must be refused.
  static std::string refusal(const std::string& text) {
    try {
      score(text);
    } catch (const scenario::LogRefused& e) {
      return e.what();
    }
    ADD_FAILURE() << "not refused:\n" << text.substr(0, 400);
    return {};
  }
  static std::vector<std::string> lines() {
    std::vector<std::string> out;
    std::istringstream in(played_.log_text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
  static std::string text_of(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    return text;
  }
  // Line `row` (0: the first data row) with field `column` (its position in the header) replaced.
  static std::string with_field(int row, const std::string& column, const std::string& value) {
    std::vector<std::string> l = lines();
    std::vector<std::string> header, fields;
    std::istringstream h(l[1]), f(l[static_cast<std::size_t>(row) + 2]);
    for (std::string s; std::getline(h, s, ',');) header.push_back(s);
    for (std::string s; std::getline(f, s, ',');) fields.push_back(s);
    const auto at = std::find(header.begin(), header.end(), column) - header.begin();
    if (at >= static_cast<long>(header.size())) {
      ADD_FAILURE() << "test bug: no column " << column;
      return {};
    }
    fields[static_cast<std::size_t>(at)] = value;
    std::string joined;
    for (std::size_t i = 0; i < fields.size(); ++i) joined += (i == 0 ? "" : ",") + fields[i];
    l[static_cast<std::size_t>(row) + 2] = joined;
    return text_of(l);
  }

  static inline std::unique_ptr<scenario::TrialRunner> runner_;
  static inline Eigen::VectorXd omega_;
  static inline PlayedTrial played_;
  static inline std::unique_ptr<scenario::TrialReference> reference_;
};

TEST_F(ExecutedObstacleTrial, ALogScoresToTheBitAsTheRolloutThatWroteIt) {
  ASSERT_TRUE(played_.outcome.success) << played_.outcome.failure;
  expect_same_outcome(score(played_.log_text), played_.outcome);
}

TEST_F(ExecutedObstacleTrial, RowsAfterTheGoalIsReachedAreIgnored) {
  std::vector<std::string> l = lines();
  const double last_t = std::stod(l.back().substr(0, l.back().find(',')));
  std::string extra = l.back();
  extra.replace(0, extra.find(','), std::to_string(last_t + 0.5));
  l.push_back(extra);
  expect_same_outcome(score(text_of(l)), played_.outcome);
}

TEST_F(ExecutedObstacleTrial, AReportedFallEndsTheTrialThere) {
  const scenario::TrialOutcome fell = score(with_field(20, "fell", "1"));
  EXPECT_TRUE(fell.fell);
  EXPECT_FALSE(fell.success);
  EXPECT_EQ(fell.sums.steps, 21);
  EXPECT_EQ(fell.failure.rfind("fallen: reported by the trial program at t = ", 0), 0u) << fell.failure;
  const scenario::TrialOutcome stopped = score(with_field(20, "stopped", "1"));
  EXPECT_FALSE(stopped.fell);
  EXPECT_EQ(stopped.failure.rfind("stopped: ", 0), 0u) << stopped.failure;
}

TEST_F(ExecutedObstacleTrial, ADegradedStepIsAQpFailure) {
  const scenario::TrialOutcome degraded = score(with_field(3, "degraded", "1"));
  EXPECT_FALSE(degraded.success);
  EXPECT_EQ(degraded.degraded_steps, 1);
  EXPECT_EQ(degraded.failure.rfind("qp_failure:", 0), 0u) << degraded.failure;
}

TEST_F(ExecutedObstacleTrial, TheBadLogCorpusIsRefusedNamingLineColumnAndValue) {
  const std::string tau = "tau_" + reference_->torque_joints.front();
  std::vector<std::string> l = lines();
  struct Case {
    std::string name, text, expected;
  };
  std::vector<Case> cases;
  cases.push_back({"empty", "", "no '# trial_id: ID' line"});
  cases.push_back({"no trial id", text_of({l.begin() + 1, l.end()}), "no '# trial_id: ID' line"});
  {
    std::vector<std::string> other = l;
    other[0] = "# trial_id: trial_0001-0000000000000000";
    cases.push_back({"another trial", text_of(other), "the log is of trial 'trial_0001-0000000000000000', not of the trial asked for"});
  }
  cases.push_back({"header only", text_of({l.begin(), l.begin() + 2}), "no rows after the header"});
  {
    std::vector<std::string> missing = l;
    missing[1].replace(missing[1].find("," + tau + ","), tau.size() + 1, ",renamed");
    cases.push_back({"missing column", text_of(missing), "line 2: no column '" + tau + "'"});
  }
  {
    std::vector<std::string> twice = l;
    twice[1].replace(twice[1].find(",act_y,"), 7, ",act_x,");
    cases.push_back({"repeated column", text_of(twice), "line 2: column 'act_x' appears twice"});
  }
  cases.push_back({"NaN", with_field(4, "act_x", "nan"), "line 7, column 'act_x': 'nan' is not finite"});
  cases.push_back({"infinity", with_field(4, tau, "-inf"), "line 7, column '" + tau + "': '-inf' is not finite"});
  cases.push_back({"text", with_field(5, "act_z", "0.3m"), "line 8, column 'act_z': '0.3m' is not a number"});
  cases.push_back({"empty field", with_field(5, "t", ""), "line 8, column 't': '' is not a number"});
  cases.push_back({"flag", with_field(6, "fell", "2"), "line 9, column 'fell': 2 is not a flag (0 or 1)"});
  cases.push_back({"time backwards", with_field(10, "t", "0.05"), "line 13, column 't': t = 0.05 s does not come after"});
  cases.push_back({"late start", with_field(0, "t", "0.5"), "line 3, column 't': the first row is at t = 0.5 s"});
  cases.push_back({"past the time limit", with_field(static_cast<int>(l.size()) - 3, "t", "99"),
                   "column 't': t = 99 s is past the trial's time limit"});
  {
    std::vector<std::string> cut = l;
    cut.back() = cut.back().substr(0, cut.back().size() / 2);
    cases.push_back({"half a line", text_of(cut), "fields; the header has"});
  }
  cases.push_back({"cut short", text_of({l.begin(), l.begin() + 40}), "before the trial ended: the goal was not reached"});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string why = refusal(c.text);
    EXPECT_NE(why.find(c.expected), std::string::npos) << why;
    EXPECT_EQ(why.rfind("log.csv: ", 0), 0u) << why;
  }
}

TEST(ExecutedTrial, AFloatingBaseTrialScoresToTheBitAsItsRollout) {
  const scenario::TrialRunner runner = testing::shipped_runner("heavy_weight.yaml");
  const PlayedTrial played = testing::play(runner, runner.default_omega(), "heavy_weight_nominal");
  const scenario::TrialReference reference = runner.reference(runner.default_omega());
  const scenario::ExecutedTrial log = scenario::parse_executed_trial(played.log_text, "heavy.csv", reference, played.id);
  expect_same_outcome(scenario::score_executed_trial(runner.scenario(), reference, log, "heavy.csv"), played.outcome);
}

TEST(ExecutedTrial, AMissingLogFileIsRefused) {
  const scenario::TrialRunner runner = testing::shipped_runner("obstacle_avoidance.yaml");
  try {
    scenario::read_executed_trial("/nonexistent/log.csv", runner.reference(runner.default_omega()), "x");
    FAIL() << "not refused";
  } catch (const scenario::LogRefused& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/log.csv: the trial's log was not written"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wbtune::execution
