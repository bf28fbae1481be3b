// The disturbance scenarios of issue 14 against their physical outcome: the nominal trial
// fails for the stated reason (the hand misses, the robot stands), the same scenario without
// its disturbance reaches the goal, and an omega that BO found reaches it with the
// disturbance. Also: what model_error does to the simulated scene, and that several
// disturbances in one scenario combine.
#include "../common/expect_error.hpp"
#include "scenario_test_support.hpp"
#include "wbtune/scenario/disturbances/actuator_fault.hpp"
#include "wbtune/scenario/disturbances/model_error.hpp"
#include "wbtune/scenario/disturbances/obstacle.hpp"
#include "wbtune/scenario/disturbances/push.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"
#include "wbtune/simulation/whole_body_control_law.hpp"

#include <gtest/gtest.h>

namespace wbtune::scenario {
namespace {

using namespace wbtune::scenario::testing;

Scenario shipped(const std::string& file) { return load_scenario(write_temp(file, shipped_yaml(file))); }

struct DisturbanceCase {
  const char* file;
  double nominal_goal_error;  // m, measured (the header of the scenario file)
  std::vector<double> fixed_omega;  // found by BO (the header of the scenario file)
};

void PrintTo(const DisturbanceCase& c, std::ostream* out) { *out << c.file; }

class DisturbanceScenario : public ::testing::TestWithParam<DisturbanceCase> {};

TEST_P(DisturbanceScenario, NominalMissesStandingWithoutTheDisturbanceReachesAndBoOmegaReaches) {
  const DisturbanceCase& c = GetParam();
  Scenario s = shipped(c.file);
  ASSERT_EQ(s.disturbances.size(), 1u);
  const TrialOutcome nominal = TrialRunner(s).run(TrialRunner(s).default_omega());
  EXPECT_FALSE(nominal.success);
  EXPECT_FALSE(nominal.fell) << nominal.failure;
  EXPECT_TRUE(nominal.failure.empty()) << nominal.failure;
  EXPECT_GT(nominal.goal_error, s.termination.goal_tolerance);
  EXPECT_NEAR(nominal.goal_error, c.nominal_goal_error, 0.002);
  EXPECT_NEAR(nominal.sim_time, s.termination.time_limit, 0.02);  // ran to the end: a miss, not a fall

  Scenario undisturbed = s;
  undisturbed.disturbances = DisturbanceList{};
  const TrialRunner clean(undisturbed);
  const TrialOutcome reached = clean.run(clean.default_omega());
  EXPECT_TRUE(reached.success) << reached.failure << " goal error " << reached.goal_error;

  const TrialRunner runner(s);
  const Eigen::VectorXd omega = Eigen::Map<const Eigen::VectorXd>(c.fixed_omega.data(), static_cast<Eigen::Index>(c.fixed_omega.size()));
  const TrialOutcome fixed = runner.run(omega);
  EXPECT_TRUE(fixed.success) << fixed.failure << " goal error " << fixed.goal_error;
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, DisturbanceScenario,
    ::testing::Values(DisturbanceCase{"push_reach.yaml", 0.038, {0.15, 0.15, 0.07, 2.0}},
                      DisturbanceCase{"model_error_reach.yaml", 0.048, {0.15, 0.15, 0.07, 2.0}},
                      DisturbanceCase{"weak_arm_reach.yaml", 0.038, {0.1383877, 0.0886407, 0.0380486, 2.5420485}}),
    [](const ::testing::TestParamInfo<DisturbanceCase>& info) {
      std::string name = info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(ModelError, ScalesTheSimulatedBodiesAndNotTheControllersModel) {
  Scenario s = shipped("model_error_reach.yaml");
  const TrialRunner runner(s);
  const ModelErrorSpec& error = *s.disturbances.of_type<ModelErrorSpec>().at(0);
  EXPECT_EQ(error.mass_scale, 1.5);
  EXPECT_EQ(error.inertia_scale, 1.5);  // follows the mass unless given
  // Applied to a simulator of the same scene, as prepare() does for every trial.
  control::WholeBodyController controller(runner.robot());
  simulation::WholeBodyControlLaw law(controller);
  simulation::Simulator sim(simulation::load_scene(s.scene), law);
  const mjModel original = *sim.scene_model();
  const int hand = sim.scene_body("r_hand");
  const double mass = original.body_mass[hand], inertia = original.body_inertia[3 * hand];
  TrialPreparation preparation{runner.robot(), sim, controller};
  error.prepare(preparation);
  EXPECT_DOUBLE_EQ(sim.scene_model()->body_mass[hand], 1.5 * mass);
  EXPECT_DOUBLE_EQ(sim.scene_model()->body_inertia[3 * hand], 1.5 * inertia);
  const mjModel* robot = runner.robot().mj();
  EXPECT_DOUBLE_EQ(robot->body_mass[mj_name2id(robot, mjOBJ_BODY, "r_hand")], mass);  // the controller's model unchanged
}

TEST(Disturbances, SeveralCombineAndEachAddsItsEffect) {
  // The push and the weak arm together miss by more than either alone.
  const std::string push_entry = "  - type: push\n    body: r_forearm\n    force: [0, 0, -4]\n    time: 1.5\n    duration: 13.5\n";
  const std::string scale = "    torque_scale: 0.8                   # the fraction of the command that reaches the joint\n";
  const std::string yaml = edited(shipped_yaml("weak_arm_reach.yaml"), scale, scale + push_entry);
  const Scenario both = load_scenario(write_temp("weak_arm_and_push.yaml", yaml));
  ASSERT_EQ(both.disturbances.size(), 2u);
  EXPECT_EQ(both.disturbances.of_type<ActuatorFaultSpec>().size(), 1u);
  EXPECT_EQ(both.disturbances.of_type<PushSpec>().size(), 1u);
  const TrialRunner runner(both);
  const TrialOutcome outcome = runner.run(runner.default_omega());
  EXPECT_FALSE(outcome.success);
  EXPECT_GT(outcome.goal_error, 0.045) << outcome.failure;
}

TEST(Disturbances, ActuatorDelayIsFeltAsATrackingError) {
  // The fixed-base reach of the obstacle scenario without its plate, on time and with every
  // right-arm motor 5 control periods (50 ms) late: the late arm tracks its reference worse.
  Scenario on_time = load_scenario(write_temp("obstacle_free.yaml", obstacle_yaml()));
  on_time.disturbances.remove_type<ObstacleSpec>();
  Scenario late = on_time;
  auto delay = std::make_unique<ActuatorFaultSpec>();
  delay->joints = {"r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow"};
  delay->delay_periods = 5;
  late.disturbances.add(std::move(delay));
  const TrialRunner a_runner(on_time), b_runner(late);
  const TrialOutcome a = a_runner.run(a_runner.default_omega());
  const TrialOutcome b = b_runner.run(b_runner.default_omega());
  EXPECT_TRUE(a.success) << a.failure;
  EXPECT_GT(b.sums.tracking, 1.5 * a.sums.tracking) << "tracking sums " << a.sums.tracking << " vs " << b.sums.tracking;
}

}  // namespace
}  // namespace wbtune::scenario
