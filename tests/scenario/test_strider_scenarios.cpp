// Strider, a humanoid that is not iCub (other names, 5-joint legs, hexagonal soles), driven by
// scenario files and robot descriptions alone, against the physical outcome: the fixed-base
// reach and the floating-base balance-and-reach reach their goals, the floating robot standing
// on the description's contact polygons; the obstacle scenario fails nominally under the plate
// and Bayesian optimisation gets past it.
#include "scenario_test_support.hpp"
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <nlohmann/json.hpp>

namespace wbtune::scenario {
namespace {

using namespace wbtune::scenario::testing;

std::string shipped(const std::string& name) { return std::string(WBTUNE_SOURCE_DIR) + "/scenarios/" + name; }

TEST(StriderScenarios, TheDescriptionGivesTheRobotItsRolesAndItsHexagonalSoles) {
  const TrialRunner runner(load_scenario(shipped("strider_balance_reach.yaml")));
  const model::RobotDescription& d = runner.robot().description();
  EXPECT_TRUE(runner.robot().floating_base());
  EXPECT_EQ(d.right_hand_frame, "right_palm");
  EXPECT_EQ(d.left_sole_frame, "left_foot_sole");
  EXPECT_EQ(d.left_sole_points.size(), 6u);
  EXPECT_EQ(d.right_sole_points.size(), 6u);
  EXPECT_TRUE(runner.scenario().contacts);  // the default for a described floating robot with soles
  for (const char* joint : {"left_hip_roll", "left_hip_pitch", "left_knee", "left_ankle_pitch", "left_ankle_roll"})
    EXPECT_NO_THROW(runner.robot().joint_dof(joint)) << joint;
  EXPECT_THROW(runner.robot().joint_dof("r_elbow"), Error);  // nothing of iCub
}

TEST(StriderScenarios, FixedBaseReachGetsThePalmToTheGoal) {
  const TrialRunner runner(load_scenario(shipped("strider_reach.yaml")));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_TRUE(nominal.success) << nominal.failure << ", goal error " << nominal.goal_error;
  EXPECT_LE(nominal.goal_error, 0.03);
  EXPECT_EQ(nominal.degraded_steps, 0);
}

TEST(StriderScenarios, FloatingBaseBalanceAndReachGetsThereStanding) {
  const TrialRunner runner(load_scenario(shipped("strider_balance_reach.yaml")));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_TRUE(nominal.success) << nominal.failure << ", goal error " << nominal.goal_error;
  EXPECT_FALSE(nominal.fell);
  EXPECT_LE(nominal.goal_error, 0.03);
  EXPECT_EQ(nominal.degraded_steps, 0);
  EXPECT_GT(nominal.sim_time, 2.0);  // a real reach, not a goal at the start
}

TEST(StriderScenarios, ObstacleFailsNominallyAndBayesianOptimisationGetsPast) {
  const TrialRunner runner(load_scenario(shipped("strider_obstacle.yaml")));
  const TrialOutcome nominal = runner.run(runner.default_omega());
  EXPECT_FALSE(nominal.success);
  EXPECT_GT(nominal.goal_error, 0.08);
  // Without the plate the same nominal trial succeeds: the plate, nothing else, makes it fail.
  const std::string yaml = edited(shipped_yaml("strider_obstacle.yaml"), "    time: 1.2\n", "    time: 100.0\n");
  const TrialRunner unobstructed(load_scenario(write_temp("strider_no_plate.yaml", yaml)));
  EXPECT_TRUE(unobstructed.run(unobstructed.default_omega()).success);

  optim::TaskOptimizationOptions options;
  options.out_dir = temp_dir("strider_obstacle");
  options.max_trials = 12;
  const record::RunSummary summary = optim::optimize_task(runner, options);
  EXPECT_FALSE(summary.nominal.success);
  EXPECT_TRUE(summary.optimized.success) << record::to_json(summary).dump(2);
  ASSERT_TRUE(summary.trials_to_success.has_value());
  EXPECT_LE(*summary.trials_to_success, 8);
  // The run says which robot the controller knew, for the report and the user's own tools.
  EXPECT_TRUE(summary.robot_description.ends_with("models/strider_fixed.robot.yaml"));
  EXPECT_TRUE(summary.robot_model.ends_with("models/strider_fixed.xml"));
}

}  // namespace
}  // namespace wbtune::scenario

namespace wbtune::scenario {
namespace {

using namespace wbtune::scenario::testing;

// iCub at its zero pose (a description with an initial posture instead of the home keyframe):
// the hanging hands overlap the hip geoms, which the trial start refuses, naming the pairs.
TEST(RobotDescriptionInScenario, SelfContactsAtTheInitialPostureAreRefusedByName) {
  const std::string models = std::string(WBTUNE_SOURCE_DIR) + "/models/";
  const std::string description = write_temp("icub_zero.robot.yaml", "model: " + models + "icub_fixed.xml\nbase: fixed\n"
                                                                      "frames: {right_hand: r_hand, torso: torso}\n"
                                                                      "initial_posture: {torso_pitch: 0.0}\n");
  const std::string yaml = edited(obstacle_yaml(), models + "icub_fixed.robot.yaml", description);
  try {
    const TrialRunner runner(load_scenario(write_temp("icub_zero.yaml", yaml)));
    FAIL() << "a robot touching itself at the start was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("self-contact"), std::string::npos) << message;
    EXPECT_NE(message.find("initial posture"), std::string::npos) << message;
    EXPECT_NE(message.find(" / "), std::string::npos) << message;  // a named pair
    EXPECT_NE(message.find("collisions: environment"), std::string::npos) << message;
  }
  // The same zero posture with `collisions: environment`: the robot's parts no longer touch.
  const std::string apart = write_temp("icub_zero_env.robot.yaml", "model: " + models + "icub_fixed.xml\nbase: fixed\n"
                                                                   "frames: {right_hand: r_hand, torso: torso}\n"
                                                                   "initial_posture: {torso_pitch: 0.0}\ncollisions: environment\n");
  EXPECT_NO_THROW(TrialRunner(load_scenario(write_temp("icub_zero_env.yaml", edited(obstacle_yaml(), models + "icub_fixed.robot.yaml", apart)))));
  // The same description at the home posture starts cleanly.
  const std::string home = write_temp("icub_home.robot.yaml", "model: " + models + "icub_fixed.xml\nbase: fixed\n"
                                                              "frames: {right_hand: r_hand, torso: torso}\nkeyframe: home\n");
  EXPECT_NO_THROW(TrialRunner(load_scenario(write_temp("icub_home.yaml", edited(obstacle_yaml(), models + "icub_fixed.robot.yaml", home)))));
}

}  // namespace
}  // namespace wbtune::scenario
