// The heavy-weight scenario against its physical outcome: the floating robot stands through
// every trial; the cube's weight, which the controller does not know, makes the hand sag so
// that the nominal trial ends short of the goal; a middle waypoint moved towards the goal,
// higher and earlier reaches it; told the payload, the controller reaches it nominally.
#include "scenario_test_support.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gmock/gmock.h>

namespace wbtune::scenario {
namespace {

using namespace wbtune::scenario::testing;

std::string shipped() { return std::string(WBTUNE_SOURCE_DIR) + "/scenarios/heavy_weight.yaml"; }

// The shipped scenario with its model paths pointing into the source tree.
std::string heavy_weight_yaml() {
  std::string text = read_text(shipped());
  const std::string relative = "../models/";
  const std::string absolute = std::string(WBTUNE_SOURCE_DIR) + "/models/";
  for (std::size_t at = text.find(relative); at != std::string::npos; at = text.find(relative, at + absolute.size()))
    text.replace(at, relative.size(), absolute);
  return text;
}

const std::string payload_block = "    body: payload\n    mass: 0.5\n";

TEST(HeavyWeightScenario, LoadsAsTheFloatingBaseSetUp) {
  const Scenario s = load_scenario(shipped());
  EXPECT_TRUE(s.contacts);
  ASSERT_EQ(s.payloads.size(), 1u);
  EXPECT_FALSE(s.payloads[0].known_to_controller);
  const TrialRunner runner(s);
  // omega = [x, y, z, t] of the middle waypoint: the paper's (0.10, 0.10, 0.05) m at 3.0 s,
  // the time following from the 0.05 m/s maximum velocity (0.15 m / 0.05 m/s).
  const Eigen::VectorXd omega = runner.default_omega();
  ASSERT_EQ(omega.size(), 4);
  EXPECT_THAT(std::vector<double>(omega.data(), omega.data() + 4),
              ::testing::Pointwise(::testing::DoubleNear(1e-9), std::vector<double>{0.10, 0.10, 0.05, 3.0}));
  const Eigen::VectorXd width = runner.bounds().upper - runner.bounds().lower;
  EXPECT_NEAR(width(0), 0.10, 1e-12);
  EXPECT_NEAR(width(1), 0.10, 1e-12);
  EXPECT_NEAR(width(2), 0.04, 1e-12);
  EXPECT_NEAR(width(3), 2.0, 1e-12);
}

TEST(HeavyWeightScenario, NominalTrialEndsShortOfTheGoalStanding) {
  const TrialRunner runner(load_scenario(shipped()));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_FALSE(nominal.success);
  EXPECT_FALSE(nominal.fell);
  EXPECT_TRUE(nominal.failure.empty()) << nominal.failure;
  EXPECT_GT(nominal.goal_error, 0.03);
  EXPECT_NEAR(nominal.sim_time, 15.0, 0.02);  // ran to the time limit
  EXPECT_EQ(nominal.degraded_steps, 0);
}

TEST(HeavyWeightScenario, WaypointNearerTheGoalHigherAndEarlierReachesIt) {
  const TrialRunner runner(load_scenario(shipped()));
  const TrialOutcome good = runner.run(Eigen::Vector4d(0.10, 0.15, 0.07, 2.0));
  EXPECT_TRUE(good.success) << "goal error " << good.goal_error << " " << good.failure;
  EXPECT_FALSE(good.fell);
  EXPECT_EQ(good.degraded_steps, 0);
}

TEST(HeavyWeightScenario, TheUnknownPayloadIsWhatMakesTheNominalTrialFail) {
  // Told the cube's weight at its centre (4 cm along the palm normal of site r_hand, here in
  // the r_hand body frame), the controller compensates it and the nominal trial succeeds.
  const std::string yaml = edited(heavy_weight_yaml(), payload_block,
                                  payload_block + "    known_to_controller: true\n    frame: r_hand\n"
                                                  "    offset: [-0.057654, -0.045557, 0.013694]\n");
  const TrialRunner runner(load_scenario(write_temp("heavy_weight_known.yaml", yaml)));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_TRUE(nominal.success) << "goal error " << nominal.goal_error << " " << nominal.failure;
  EXPECT_EQ(nominal.degraded_steps, 0);
}

TEST(HeavyWeightScenario, PayloadFrameNeedsKnownToController) {
  const std::string yaml = edited(heavy_weight_yaml(), payload_block, payload_block + "    frame: r_hand\n");
  try {
    load_scenario(write_temp("heavy_weight_frame_only.yaml", yaml));
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("frame"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("known_to_controller"));
  }
}

TEST(HeavyWeightScenario, KnownPayloadOnAnUnknownFrameNamesIt) {
  const std::string yaml = edited(heavy_weight_yaml(), payload_block,
                                  payload_block + "    known_to_controller: true\n    frame: r_palm_typo\n    offset: [0, 0, 0]\n");
  const TrialRunner runner(load_scenario(write_temp("heavy_weight_bad_frame.yaml", yaml)));
  try {
    runner.run(runner.default_omega());
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("r_palm_typo"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("disturbances"));
  }
}

}  // namespace
}  // namespace wbtune::scenario
