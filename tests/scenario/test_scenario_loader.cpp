// The scenario loader: the shipped files load with the paper's values, and every kind of bad
// input is an Error naming the file, the key and the value.
#include "scenario_test_support.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gmock/gmock.h>

namespace wbtune::scenario {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using namespace wbtune::scenario::testing;

TEST(ScenarioLoader, ObstacleScenarioHasThePapersOmegaAndBounds) {
  const TrialRunner runner(load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml"));
  EXPECT_EQ(runner.scenario().name, "obstacle_avoidance");
  ASSERT_EQ(runner.variable_names(), (std::vector<std::string>{"z'", "t'"}));
  // Eq. 16: the waypoint inserted at t' = 1.25 s lies on the minimum-jerk profile: z' = 0.125 m.
  EXPECT_NEAR(runner.default_omega()(0), 0.125, 1e-12);
  EXPECT_NEAR(runner.default_omega()(1), 1.25, 1e-12);
  // Eq. 17 with the authors' time margins.
  EXPECT_NEAR(runner.bounds().lower(0), 0.0, 1e-12);
  EXPECT_NEAR(runner.bounds().upper(0), 0.25, 1e-12);
  EXPECT_NEAR(runner.bounds().lower(1), 0.25, 1e-12);
  EXPECT_NEAR(runner.bounds().upper(1), 2.4, 1e-12);
  // Grid resolution: 3 cm and t_n / 20.
  EXPECT_NEAR(runner.grid_steps()(0), 0.03, 1e-12);
  EXPECT_NEAR(runner.grid_steps()(1), 0.125, 1e-12);
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> expected;  // substrings of the message besides the file name
};

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsAnErrorNamingFileKeyAndValue) {
  const BadCase& c = GetParam();
  const std::string file = write_temp(std::string(c.name) + ".yaml", edited(obstacle_yaml(), c.from, c.to));
  try {
    const TrialRunner runner(load_scenario(file));
    FAIL() << "no error for " << c.name;
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(file));
    for (const std::string& part : c.expected) EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadScenario,
    ::testing::Values(
        BadCase{"unknown_top_key", "name: obstacle_avoidance", "name: obstacle_avoidance\ncolour: blue", {"colour", "unknown key"}},
        BadCase{"unknown_task_key", "    kp: 20\n", "    kp: 20\n    kpp: 3\n", {"tasks[0]", "kpp"}},
        BadCase{"kp_not_a_number", "    kp: 20\n", "    kp: fast\n", {"tasks[0].kp", "fast", "number"}},
        BadCase{"kp_nan", "    kp: 20\n", "    kp: .nan\n", {"tasks[0].kp", "finite"}},
        BadCase{"kp_negative", "    kp: 20\n", "    kp: -20\n", {"tasks[0].kp", "> 0"}},
        BadCase{"missing_time_limit", "  time_limit: 10.0\n", "\n", {"termination", "time_limit"}},
        BadCase{"unknown_task_type", "    type: posture\n", "    type: gesture\n", {"tasks[1].type", "gesture", "joint_posture"}},
        BadCase{"missing_model_file", "icub_fixed.xml", "icub_missing.xml", {"robot.model", "icub_missing.xml", "not found"}},
        BadCase{"non_increasing_times", "times: [0.0, 2.5]", "times: [2.5, 2.5]", {"times", "increase"}},
        BadCase{"wrong_times_count", "times: [0.0, 2.5]", "times: [0.0, 1.0, 2.5]", {"times", "expected 2"}},
        BadCase{"waypoint_row_size", "[0, 0, 0.25]]", "[0, 0.25]]", {"waypoints", "row 1"}},
        BadCase{"unknown_optimised_task", "  task: right_hand\n", "  task: left_foot\n", {"optimisation.task", "left_foot"}},
        BadCase{"optimised_task_without_trajectory", "  task: right_hand\n", "  task: posture\n", {"optimisation.task", "trajectory"}},
        BadCase{"unknown_coordinate", "coordinates: [z]", "coordinates: [w]", {"coordinates", "'w'"}},
        BadCase{"bad_bounds_rule", "    rule: min_max\n", "    rule: minmax\n", {"optimisation.bounds.rule", "minmax"}},
        BadCase{"negative_half_width", "    rule: min_max\n", "    rule: box\n    half_widths: [0.02, -1]\n", {"half_widths", "> 0"}},
        BadCase{"unknown_optimizer", "  optimizer: bo\n", "  optimizer: cmaes2\n", {"optimisation.optimizer", "cmaes2"}},
        BadCase{"max_trials_zero", "  max_trials: 30\n", "  max_trials: 0\n", {"max_trials", ">= 1"}},
        BadCase{"weight_modulation_out_of_range", "min: 0.01}", "min: 1.5}", {"weight_modulation.min", "[0, 1]"}},
        BadCase{"unknown_disturbance", "  - type: obstacle\n", "  - type: earthquake\n", {"disturbances[0].type", "earthquake"}},
        BadCase{"disturbance_unknown_task", "    relative_to_task: right_hand\n", "    relative_to_task: head\n", {"relative_to_task", "head"}},
        BadCase{"offset_size", "    offset: [0.0, 0.0, 0.12]", "    offset: [0.0, 0.12]", {"disturbances[0].offset", "expected 3"}},
        BadCase{"duplicate_task_name", "  - name: torso\n", "  - name: posture\n", {"posture", "used twice"}},
        BadCase{"inserted_waypoint_outside", "insert_waypoints: [1.25]", "insert_waypoints: [3.0]", {"optimisation", "3"}},
        BadCase{"waypoint_index_out_of_range", "{waypoint: 1, coordinates", "{waypoint: 7, coordinates", {"optimisation", "7"}},
        BadCase{"malformed_yaml", "tasks:\n", "tasks: [\n", {"malformed YAML"}},
        BadCase{"bo_unknown_setting", "data_driven: {factor: 4}", "data_driven: {factr: 4}", {"factr"}}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(ScenarioLoader, MissingFileIsAnError) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), Error);
  try {
    load_scenario("/nonexistent/scenario.yaml");
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("/nonexistent/scenario.yaml"), HasSubstr("cannot open")));
  }
}

}  // namespace
}  // namespace wbtune::scenario
