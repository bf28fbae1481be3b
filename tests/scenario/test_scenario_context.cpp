// Contexts (scenario/scenario_context.hpp): what the shipped files declare is read back from
// their fields, set exactly by with_context, kept out of the identity while every other change
// enters it, and every mistake in a context section is named with file, line and value.
#include "../common/expect_error.hpp"
#include "scenario_test_support.hpp"
#include "wbtune/scenario/disturbances/actuator_fault.hpp"
#include "wbtune/scenario/disturbances/model_error.hpp"
#include "wbtune/scenario/disturbances/obstacle.hpp"
#include "wbtune/scenario/disturbances/payload.hpp"
#include "wbtune/scenario/disturbances/push.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

namespace wbtune::scenario {
namespace {

using testing::edited;
using testing::shipped_yaml;

Scenario shipped(const std::string& file) { return load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/" + file); }
Scenario from_text(const std::string& text) { return parse_scenario(text, "edited.yaml", std::string(WBTUNE_SOURCE_DIR) + "/scenarios"); }

TEST(ScenarioContext, ShippedFilesDeclareTheirInstanceAndReadItFromTheirFields) {
  const Scenario weight = shipped("heavy_weight.yaml");
  ASSERT_EQ(weight.context.names(), (std::vector<std::string>{"payload_mass_kg", "target_x_m", "target_y_m", "target_z_m"}));
  EXPECT_EQ(weight.context.values(0), 1.0);
  EXPECT_EQ(weight.context.values(1), 0.15);
  EXPECT_EQ(weight.context.values(2), 0.25);
  EXPECT_EQ(weight.context.values(3), 0.0);
  const Scenario push = shipped("push_reach.yaml");
  EXPECT_EQ(push.context.values(0), 4.0);  // |[0, 0, -4]|: a list's value is its length
  EXPECT_EQ(push.context.values(1), 1.5);
  EXPECT_EQ(shipped("obstacle_course.yaml").context.values(1), 0.24);
  EXPECT_FALSE(shipped("strider_reach.yaml").context.declared());
  EXPECT_EQ(weight.context.identity.size(), 16u);
}

TEST(ScenarioContext, WithContextSetsTheFieldsExactlyAndKeepsAForcesDirection) {
  const Scenario push = shipped("push_reach.yaml");
  const Scenario harder = with_context(push, Eigen::Vector2d(5.0, 1.25));
  const PushSpec& p = *harder.disturbances.of_type<PushSpec>().front();
  EXPECT_EQ(p.force, Eigen::Vector3d(0.0, 0.0, -5.0));
  EXPECT_EQ(p.time, 1.25);
  EXPECT_EQ(harder.file, push.file);
  EXPECT_EQ(harder.context.values, Eigen::Vector2d(5.0, 1.25));

  const Scenario weight = shipped("heavy_weight.yaml");
  Eigen::VectorXd values(4);
  values << 0.1 + 0.2, 0.17, 0.23, -0.01;  // 0.30000000000000004 must survive the YAML text
  values(0) += 1.0;
  const Scenario moved = with_context(weight, values);
  EXPECT_EQ(moved.disturbances.of_type<PayloadSpec>().front()->mass, values(0));
  const TaskSpec& hand = moved.task("right_hand");
  EXPECT_EQ(hand.trajectory->points(2, 0), 0.17);
  EXPECT_EQ(hand.trajectory->points(2, 1), 0.23);
  EXPECT_EQ(hand.trajectory->points(2, 2), -0.01);
  EXPECT_EQ(hand.trajectory->points(1, 0), 0.10);  // the other waypoints are the file's
}

TEST(ScenarioContext, TheIdentityLeavesOutContextValuesAndWordsButNotTheProblem) {
  const Scenario weight = shipped("heavy_weight.yaml");
  Eigen::VectorXd values = weight.context.values;
  values(0) = 1.4;
  EXPECT_EQ(with_context(weight, values).context.identity, weight.context.identity);
  const std::string text = shipped_yaml("heavy_weight.yaml");
  EXPECT_EQ(from_text(text).context.identity, weight.context.identity) << "the robot files count by content, not by path";
  EXPECT_EQ(from_text(edited(text, "name: heavy_weight", "name: another_name")).context.identity, weight.context.identity);
  EXPECT_EQ(from_text(edited(text, "  seed: 1", "  seed: 7")).context.identity, weight.context.identity);
  EXPECT_NE(from_text(edited(text, "kp: 70", "kp: 71")).context.identity, weight.context.identity);
  EXPECT_NE(from_text(edited(text, "half_widths: [0.05, 0.05, 0.02, 1.0]", "half_widths: [0.05, 0.05, 0.03, 1.0]")).context.identity,
            weight.context.identity);
  EXPECT_NE(shipped("push_reach.yaml").context.identity, weight.context.identity);
}

TEST(ScenarioContext, MistakesAreNamedWithFileLineAndValue) {
  const std::string text = shipped_yaml("heavy_weight.yaml");
  const std::string entry = R"({name: payload_mass_kg, field: "disturbances[payload].mass", range: [0.6, 1.7]})";
  const auto with_entry = [&](const std::string& replacement) { return edited(text, entry, replacement); };
  expect_error_mentioning([&] { from_text(with_entry(R"({name: payload_mass_kg, field: "disturbances[payload].mas", range: [0.6, 1.7]})")); },
                          {"edited.yaml:", "context[0]", "disturbances[payload].mas", "no key 'mas'"});
  expect_error_mentioning([&] { from_text(with_entry(R"({name: payload_mass_kg, field: "disturbances[weight].mass", range: [0.6, 1.7]})")); },
                          {"edited.yaml:", "no entry has name or type 'weight'"});
  expect_error_mentioning([&] { from_text(with_entry(R"({name: payload_mass_kg, field: "disturbances[payload].body", range: [0.6, 1.7]})")); },
                          {"edited.yaml:", "disturbances[payload].body", "neither a number nor a list of numbers"});
  EXPECT_EQ(from_text(with_entry(R"({name: payload_mass_kg, field: "disturbances[payload].mass", range: [1.2, 1.7]})")).context.values(0), 1.0)
      << "the file's own value may lie outside the range";
  expect_error_mentioning([&] { from_text(with_entry(R"({name: payload_mass_kg, field: "disturbances[payload].mass", range: [1.7, 0.6]})")); },
                          {"edited.yaml:", "range", "low < high"});
  expect_error_mentioning([&] { from_text(with_entry(R"({name: target_x_m, field: "disturbances[payload].mass", range: [0.6, 1.7]})")); },
                          {"edited.yaml:", "'target_x_m' is declared twice"});
  expect_error_mentioning(
      [&] { from_text(with_entry(R"({name: payload_mass_kg, fields: ["disturbances[payload].mass", "disturbances[payload].modelled_mass"], range: [0.4, 1.7]})")); },
      {"edited.yaml:", "modelled_mass", "holds 0.5", "the same in all its fields"});
  expect_error_mentioning([&] { from_text(with_entry(R"({name: payload_mass_kg, field: "tasks[9].kp", range: [0.6, 1.7]})")); },
                          {"edited.yaml:", "[9] is beyond the list's 5 entries"});
  const Scenario weight = shipped("heavy_weight.yaml");
  Eigen::VectorXd values = weight.context.values;
  values(0) = 2.5;
  expect_error_mentioning([&] { with_context(weight, values); }, {"heavy_weight.yaml:", "payload_mass_kg = 2.5", "[0.6, 1.7]"});
  expect_error_mentioning([&] { with_context(weight, Eigen::VectorXd::Ones(2)); }, {"heavy_weight.yaml", "2 context values", "declares 4"});
  expect_error_mentioning([&] { (void)weight.context.index("mass"); }, {"'mass' is not declared", "payload_mass_kg"});
}

}  // namespace
}  // namespace wbtune::scenario
