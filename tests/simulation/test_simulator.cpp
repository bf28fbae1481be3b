// Simulator mechanics: name mapping into a scene with extra bodies, zero-order hold, pushes,
// and clean ends of a trial (fall, MuJoCo warning).
#include "closed_loop_setup.hpp"
#include "wbtune/common/error.hpp"

#include <cmath>
#include <limits>

namespace wbtune::simulation {
namespace {

using testing::model_path;

TEST(Simulator, MapsRobotCoordinatesIntoASceneWithExtraBodies) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  control::WholeBodyController controller(robot);
  Simulator sim(model_path("scene_heavy_weight.xml"), controller);
  sim.reset("stand");
  const control::RobotState& state = sim.robot_state();
  EXPECT_LT((state.qpos - robot.keyframe_qpos("stand")).norm(), 1e-12);
  EXPECT_EQ(state.qvel.size(), robot.nv());
  // Writing a robot state leaves the payload's coordinates alone.
  const mjModel* m = sim.scene_model();
  const int payload_qpos = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "payload")];
  const double payload_z = sim.scene_data()->qpos[payload_qpos + 2];
  control::RobotState moved = state;
  moved.qpos[2] += 0.01;
  moved.qvel[7] = 0.3;
  sim.set_robot_state(moved);
  EXPECT_DOUBLE_EQ(sim.scene_data()->qpos[payload_qpos + 2], payload_z);
  const control::RobotState& read = sim.robot_state();
  EXPECT_LT((read.qpos - moved.qpos).norm(), 1e-12);
  EXPECT_LT((read.qvel - moved.qvel).norm(), 1e-12);
}

TEST(Simulator, HoldsTorquesBetweenControlStepsAndAppliesPushesInTheirWindow) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  control::WholeBodyController controller(robot);
  control::add_fixed_base_reaching_tasks(robot, controller, robot.keyframe_qpos("home"));
  SimulatorSettings settings;
  settings.control_period = 0.004;
  Simulator sim(model_path("scene_obstacle.xml"), controller, settings);
  EXPECT_EQ(sim.physics_steps_per_control(), 4);
  sim.reset("home");
  Push push;
  push.body = "r_hand";
  push.force = Eigen::Vector3d(0.0, 0.0, 5.0);
  push.start = 0.006;
  push.duration = 0.003;
  sim.add_push(push);
  const int hand = sim.scene_body("r_hand");
  for (int k = 0; k < 4; ++k) {
    const StepReport& r = sim.step();
    ASSERT_EQ(r.status, StepStatus::Ok) << r.message;
    EXPECT_EQ(r.physics_steps, 4);
    EXPECT_NEAR(r.time, 0.004 * (k + 1), 1e-12);
    // ctrl still holds the command computed at the start of the period.
    for (int j = 0; j < robot.nu(); ++j) {
      const int a = mj_name2id(sim.scene_model(), mjOBJ_ACTUATOR, robot.actuated_joint_names()[static_cast<std::size_t>(j)].c_str());
      ASSERT_GE(a, 0);
      EXPECT_DOUBLE_EQ(sim.scene_data()->ctrl[a], r.control->tau[j]);
    }
    // The last physics step of period k started at 0.004 k + 0.003; the push covers [6, 9) ms.
    const double last_start = 0.004 * k + 0.003;
    const bool pushed = last_start >= 0.006 - 1e-12 && last_start < 0.009 - 1e-12;
    EXPECT_DOUBLE_EQ(sim.scene_data()->xfrc_applied[6 * hand + 2], pushed ? 5.0 : 0.0) << "period " << k;
  }
  SimulatorSettings bad;
  bad.control_period = 0.0025;
  EXPECT_THROW(Simulator(model_path("scene_obstacle.xml"), controller, bad), Error);
  EXPECT_THROW(sim.add_push(Push{"no_such_body", {}, {}, 0.0, 1.0}), Error);
}

TEST(Simulator, WeakRobotFallsAndTheTrialEndsCleanly) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  control::WholeBodyController controller(robot);
  control::add_balancing_tasks(robot, controller, robot.keyframe_qpos("stand"), false);
  controller.set_torque_limits(Eigen::VectorXd::Constant(robot.nu(), -0.05), Eigen::VectorXd::Constant(robot.nu(), 0.05));
  Simulator sim(model_path("icub_floating.xml"), controller);
  sim.reset("stand");
  const StepReport& last = sim.run(5.0);
  EXPECT_EQ(last.status, StepStatus::Fallen) << last.message;
  EXPECT_LT(last.time, 5.0);
  EXPECT_TRUE(sim.finished());
  EXPECT_THROW(sim.step(), Error);
  sim.reset("stand");  // a new trial can start
  EXPECT_FALSE(sim.finished());
}

TEST(Simulator, MujocoWarningEndsTheTrial) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  control::WholeBodyController controller(robot);
  control::add_balancing_tasks(robot, controller, robot.keyframe_qpos("stand"), false);
  Simulator sim(model_path("scene_heavy_weight.xml"), controller);
  sim.reset("stand");
  ASSERT_EQ(sim.step().status, StepStatus::Ok);
  // A non-finite coordinate of a scene body the controller does not see: MuJoCo warns and resets.
  const mjModel* m = sim.scene_model();
  sim.scene_data()->qvel[m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "payload")]] = std::numeric_limits<double>::infinity();
  const StepReport& r = sim.step();
  EXPECT_TRUE(r.status == StepStatus::MujocoWarning || r.status == StepStatus::NonFiniteState) << to_string(r.status);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(sim.finished());
}

}  // namespace
}  // namespace wbtune::simulation

namespace wbtune::simulation {
namespace {

// A fixed iCub holding its posture in the obstacle scene, stepped at 10 ms.
struct HoldingRobot {
  model::RobotModel robot = model::RobotModel::load_description(testing::model_path("icub_fixed.robot.yaml"));
  control::WholeBodyController controller{robot};
  std::unique_ptr<Simulator> sim;
  HoldingRobot() {
    control::add_fixed_base_reaching_tasks(robot, controller, robot.keyframe_qpos("home"));
    sim = std::make_unique<Simulator>(testing::model_path("scene_obstacle.xml"), controller);
    sim->reset("home");
  }
  int actuator(const std::string& joint) const { return mj_name2id(sim->scene_model(), mjOBJ_ACTUATOR, joint.c_str()); }
  int robot_index(const std::string& joint) const {
    const auto& names = robot.actuated_joint_names();
    return static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
  }
  // The torque the scene's motor on `joint` applies (ctrl times gain times gear).
  double applied(const std::string& joint) const {
    const mjModel* m = sim->scene_model();
    const int a = actuator(joint);
    return sim->scene_data()->ctrl[a] * m->actuator_gainprm[a * mjNGAIN] * m->actuator_gear[6 * a];
  }
};

TEST(Simulator, ActuatorFaultScalesLimitsAndDelaysTheCommandedTorque) {
  HoldingRobot scaled, limited, delayed;
  scaled.sim->add_actuator_fault({"r_shoulder_pitch", 0.5});
  limited.sim->add_actuator_fault({"r_shoulder_pitch", 1.0, 0.2});
  delayed.sim->add_actuator_fault({"r_shoulder_pitch", 1.0, std::numeric_limits<double>::infinity(), 3});
  const int j = scaled.robot_index("r_shoulder_pitch");
  std::vector<double> commanded;
  for (int k = 0; k < 8; ++k) {
    const StepReport& s = scaled.sim->step();
    ASSERT_EQ(s.status, StepStatus::Ok) << s.message;
    EXPECT_NEAR(scaled.applied("r_shoulder_pitch"), 0.5 * s.control->tau(j), 1e-9);
    const StepReport& l = limited.sim->step();
    EXPECT_LE(std::abs(limited.applied("r_shoulder_pitch")), 0.2 + 1e-12);
    EXPECT_NEAR(limited.applied("r_shoulder_pitch"), std::clamp(l.control->tau(j), -0.2, 0.2), 1e-9);
    const StepReport& d = delayed.sim->step();
    commanded.push_back(d.control->tau(j));
    // Nothing arrives for 3 periods, then the command of 3 periods before.
    EXPECT_NEAR(delayed.applied("r_shoulder_pitch"), k < 3 ? 0.0 : commanded[static_cast<std::size_t>(k - 3)], 1e-9);
  }
  // The holding torque against gravity is well above the limit: the limit really clipped.
  EXPECT_GT(std::abs(commanded.back()), 0.2);
}

TEST(Simulator, ActuatorFaultRejectsUnknownJointsAndBadValues) {
  HoldingRobot r;
  EXPECT_THROW(r.sim->add_actuator_fault({"r_shoulder_pich", 0.5}), Error);
  EXPECT_THROW(r.sim->add_actuator_fault({"r_shoulder_pitch", 0.0}), Error);
  EXPECT_THROW(r.sim->add_actuator_fault({"r_shoulder_pitch", 1.5}), Error);
  EXPECT_THROW(r.sim->add_actuator_fault({"r_shoulder_pitch", 1.0, 0.0}), Error);
  EXPECT_THROW(r.sim->add_actuator_fault({"r_shoulder_pitch", 1.0, 1.0, -1}), Error);
}

TEST(Simulator, PushInBodyAxesTurnsWithTheBody) {
  HoldingRobot world, local;
  const Eigen::Vector3d force(0.0, 0.0, 3.0), torque(0.1, 0.0, 0.0);
  world.sim->add_push({"r_hand", force, torque, 0.0, 1.0, false});
  local.sim->add_push({"r_hand", force, torque, 0.0, 1.0, true});
  world.sim->step();
  local.sim->step();
  const int hand = world.sim->scene_body("r_hand");
  const mjData* w = world.sim->scene_data();
  const mjData* l = local.sim->scene_data();
  // The wrench of the last physics step: world axes as given, body axes rotated by the hand's
  // orientation at that step (the hand is not aligned with the world at keyframe home).
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rotation(l->xmat + 9 * hand);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(w->xfrc_applied[6 * hand + k], force(k));
    EXPECT_DOUBLE_EQ(w->xfrc_applied[6 * hand + 3 + k], torque(k));
  }
  const Eigen::Vector3d applied_force(l->xfrc_applied + 6 * hand), applied_torque(l->xfrc_applied + 6 * hand + 3);
  EXPECT_LT((applied_force - rotation * force).norm(), 1e-3);  // the hand turned a little during the step
  EXPECT_LT((applied_torque - rotation * torque).norm(), 1e-4);
  EXPECT_GT((applied_force - force).norm(), 0.5);  // really rotated
}

}  // namespace
}  // namespace wbtune::simulation
