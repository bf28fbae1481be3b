// The heavy-weight scenario against its physical outcome: the floating robot stands through
// the nominal trial; the half of the 1 kg cube's weight that the controller does not model
// makes the hand sag so that the nominal trial ends short of the goal; a middle waypoint moved
// towards the goal, higher and earlier reaches it; a cube of the estimated mass is reached
// nominally; modelling all of the cube overloads the wrist, modelling none of it sags the
// hand beyond what any omega in the bounds makes up for.
#include "../common/expect_error.hpp"
#include "scenario_test_support.hpp"
#include "wbtune/scenario/disturbances/payload.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace wbtune::scenario {
namespace {

using namespace wbtune::scenario::testing;

std::string shipped() { return std::string(WBTUNE_SOURCE_DIR) + "/scenarios/heavy_weight.yaml"; }

std::string heavy_weight_yaml() { return shipped_yaml("heavy_weight.yaml"); }

const std::string modelled_line = "    modelled_mass: 0.5 ";
const std::string known_line = "    known_to_controller: true\n";
const std::string frame_line = "    frame: r_hand                      #";
const std::string offset_line = "    offset: [-0.057654, -0.045557, 0.013694]";

// The shipped scenario with the payload unknown to the controller, keeping only the keys in
// `keep` of frame, offset and modelled_mass (turned into comments otherwise).
std::string without_payload_model(const std::vector<std::string>& keep = {}) {
  std::string yaml = edited(heavy_weight_yaml(), known_line, "");
  const auto kept = [&](const std::string& key) { return std::find(keep.begin(), keep.end(), key) != keep.end(); };
  if (!kept("modelled_mass")) yaml = edited(yaml, modelled_line, "# ");
  if (!kept("frame")) yaml = edited(yaml, frame_line, "#");
  if (!kept("offset")) yaml = edited(yaml, offset_line, "#");
  return yaml;
}

TEST(HeavyWeightScenario, LoadsAsTheFloatingBaseSetUp) {
  const Scenario s = load_scenario(shipped());
  EXPECT_TRUE(s.contacts);
  const auto payloads = s.disturbances.of_type<scenario::PayloadSpec>();
  ASSERT_EQ(payloads.size(), 1u);
  EXPECT_EQ(payloads[0]->mass, 1.0);  // the paper's cube
  EXPECT_TRUE(payloads[0]->known_to_controller);
  EXPECT_EQ(payloads[0]->modelled_mass, 0.5);  // the arm's rated payload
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
  const TrialOutcome good = runner.run(Eigen::Vector4d(0.15, 0.15, 0.07, 2.0));
  EXPECT_TRUE(good.success) << "goal error " << good.goal_error << " " << good.failure;
  EXPECT_FALSE(good.fell);
  EXPECT_EQ(good.degraded_steps, 0);
}

TEST(HeavyWeightScenario, ClosestSoFarGoalErrorTellsANearMissFromAFarOne) {
  // Two failed trials: the nominal one and one whose middle waypoint is nearer the goal and
  // earlier (it passes within about 4 cm). Both end at the same static sag, so the paper's
  // instantaneous goal error scores them alike; the running minimum keeps the near miss.
  const Eigen::Vector4d near_miss(0.10, 0.10, 0.05, 2.0);
  const std::string instantaneous_yaml = edited(heavy_weight_yaml(), "  goal_error: closest_so_far\n", "  goal_error: instantaneous\n");
  const TrialRunner paper_cost(load_scenario(write_temp("heavy_weight_instantaneous.yaml", instantaneous_yaml)));
  const TrialRunner shipped_cost(load_scenario(shipped()));
  const TrialOutcome nominal_paper = paper_cost.run(paper_cost.default_omega());
  const TrialOutcome near_paper = paper_cost.run(near_miss);
  const TrialOutcome nominal_shipped = shipped_cost.run(shipped_cost.default_omega());
  const TrialOutcome near_shipped = shipped_cost.run(near_miss);
  for (const TrialOutcome* o : {&nominal_paper, &near_paper, &nominal_shipped, &near_shipped}) {
    ASSERT_FALSE(o->success);
    ASSERT_NEAR(o->sim_time, 15.0, 0.02);
  }
  // The same motion either way: only the score differs.
  EXPECT_EQ(near_paper.goal_error, near_shipped.goal_error);
  EXPECT_EQ(near_paper.sums.min_goal_error_sq, near_shipped.sums.min_goal_error_sq);
  const double nominal_closest = std::sqrt(nominal_shipped.sums.min_goal_error_sq);
  const double near_closest = std::sqrt(near_shipped.sums.min_goal_error_sq);
  EXPECT_GT(nominal_closest, 0.06);
  EXPECT_LT(near_closest, 0.045);
  EXPECT_NEAR(near_paper.goal_error, nominal_paper.goal_error, 1e-3);  // the same final sag
  EXPECT_NEAR(near_paper.sums.goal / nominal_paper.sums.goal, 1.0, 0.01);
  EXPECT_LT(near_shipped.sums.goal / nominal_shipped.sums.goal, 0.5);
}

// Algorithm 1 on the shipped scenario with one preset: the nominal trial fails, a successful
// omega is found within the paper's 11 trials, and the recommended omega succeeds.
void expect_optimisation_succeeds(const std::string& preset) {
  const TrialRunner runner(load_scenario(shipped()));
  optim::TaskOptimizationOptions options;
  options.out_dir = temp_dir("heavy_weight_optimize_" + preset);
  options.preset = preset;
  const record::RunSummary summary = optim::optimize_task(runner, options);
  EXPECT_FALSE(summary.nominal.success);
  EXPECT_FALSE(summary.nominal.fell);
  EXPECT_TRUE(summary.optimized.success) << record::to_json(summary).dump(2);
  ASSERT_TRUE(summary.trials_to_success.has_value()) << record::to_json(summary).dump(2);
  EXPECT_LE(*summary.trials_to_success, 11);
  EXPECT_LE(summary.optimized.goal_error_m.value(), 0.03);
}

TEST(HeavyWeightScenario, PaperPresetFindsASuccessfulWaypointWithinElevenTrials) { expect_optimisation_succeeds("paper"); }

TEST(HeavyWeightScenario, DefaultPresetFindsASuccessfulWaypointWithinElevenTrials) { expect_optimisation_succeeds("default"); }

TEST(HeavyWeightScenario, TheWeightBeyondTheEstimateIsWhatMakesTheNominalTrialFail) {
  // A cube of the estimated 0.5 kg is compensated by the controller: the nominal trial succeeds.
  const std::string yaml = edited(heavy_weight_yaml(), "    mass: 1.0\n", "    mass: 0.5\n");
  const TrialRunner runner(load_scenario(write_temp("heavy_weight_half.yaml", yaml)));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_TRUE(nominal.success) << "goal error " << nominal.goal_error << " " << nominal.failure;
  EXPECT_EQ(nominal.degraded_steps, 0);
}

TEST(HeavyWeightScenario, ModellingTheWholeCubeAsksTheWristForMoreThanItHas) {
  // Told the true 1 kg, the controller holds the cube level with more torque than the wrist
  // motors give (0.45 / 0.65 N m): the cube tips the hand, the orientation task pulls the body
  // after it and the robot leans past the fall threshold.
  const std::string yaml = edited(heavy_weight_yaml(), modelled_line, "    modelled_mass: 1.0 ");
  const TrialRunner runner(load_scenario(write_temp("heavy_weight_known.yaml", yaml)));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_FALSE(nominal.success);
  EXPECT_TRUE(nominal.fell) << "goal error " << nominal.goal_error;
}

TEST(HeavyWeightScenario, WithTheWholeCubeUnmodelledTheBestWaypointFallsShort) {
  // The 1 kg cube wholly unknown to the controller sags the hand about 11 cm: the omega that
  // succeeds with the shipped estimate no longer reaches the goal (the reason the shipped
  // scenario gives the controller the rated payload).
  const TrialRunner runner(load_scenario(write_temp("heavy_weight_unknown.yaml", without_payload_model())));
  const TrialOutcome best = runner.run(Eigen::Vector4d(0.15, 0.15, 0.07, 2.0));
  EXPECT_FALSE(best.success);
  EXPECT_GT(best.goal_error, 0.09) << best.failure;
}

// Each payload key that only applies to a payload known to the controller, alone without it.
TEST(HeavyWeightScenario, ModelKeysNeedKnownToController) {
  for (const std::string key : {"modelled_mass", "frame", "offset"})
    expect_error_mentioning([&] { load_scenario(write_temp("heavy_weight_" + key + "_only.yaml", without_payload_model({key}))); },
                            {key, "known_to_controller"});
}

TEST(HeavyWeightScenario, KnownPayloadOnAnUnknownFrameNamesIt) {
  const std::string yaml = edited(heavy_weight_yaml(), "    frame: r_hand ", "    frame: r_palm_typo ");
  // Found when the runner prepares its first trial, before any is run, with the entry's line.
  const Scenario s = load_scenario(write_temp("heavy_weight_bad_frame.yaml", yaml));
  expect_error_mentioning([&] { TrialRunner runner(s); }, {"heavy_weight_bad_frame.yaml:", "disturbances[0]", "r_palm_typo", "nearest"});
}

}  // namespace
}  // namespace wbtune::scenario
