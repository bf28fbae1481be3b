// The scenario loader: the shipped files load with the paper's values, and every kind of bad
// input is an Error naming the file, the key and the value.
#include "bad_scenario_corpus.hpp"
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

INSTANTIATE_TEST_SUITE_P(Corpus, BadScenario, ::testing::ValuesIn(bad_scenario_corpus()),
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
