// Simulator mechanics: name mapping into a scene with extra bodies, zero-order hold, the
// perturbation hooks on the torque path and the external forces (what a disturbance plugs into;
// the pushes and actuator faults themselves are tested with their disturbances in
// tests/scenario), a controller behind the ControlLaw interface, and clean ends of a trial
// (fall, MuJoCo warning).
#include "closed_loop_setup.hpp"
#include "../common/motor_torques.hpp"
#include "wbtune/common/error.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace wbtune::simulation {
namespace {

using testing::model_path;

TEST(Simulator, MapsRobotCoordinatesIntoASceneWithExtraBodies) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  control::WholeBodyController controller(robot);
  WholeBodyControlLaw law(controller);
  Simulator sim(model_path("scene_heavy_weight.xml"), law);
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

TEST(Simulator, HoldsTorquesBetweenControlSteps) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  control::WholeBodyController controller(robot);
  control::add_fixed_base_reaching_tasks(robot, controller, robot.keyframe_qpos("home"));
  WholeBodyControlLaw law(controller);
  SimulatorSettings settings;
  settings.control_period = 0.004;
  Simulator sim(model_path("scene_obstacle.xml"), law, settings);
  EXPECT_EQ(sim.physics_steps_per_control(), 4);
  sim.reset("home");
  for (int k = 0; k < 4; ++k) {
    const StepReport& r = sim.step();
    ASSERT_EQ(r.status, StepStatus::Ok) << r.message;
    EXPECT_EQ(r.physics_steps, 4);
    EXPECT_NEAR(r.time, 0.004 * (k + 1), 1e-12);
    ASSERT_NE(r.command, nullptr);
    EXPECT_EQ(r.command, &law.last_output()->tau);  // the report's command is the controller's output
    // ctrl still holds the command computed at the start of the period.
    for (int j = 0; j < robot.nu(); ++j) {
      const int a = mj_name2id(sim.scene_model(), mjOBJ_ACTUATOR, robot.actuated_joint_names()[static_cast<std::size_t>(j)].c_str());
      ASSERT_GE(a, 0);
      EXPECT_DOUBLE_EQ(sim.scene_data()->ctrl[a], (*r.command)[j]);
    }
  }
  SimulatorSettings bad;
  bad.control_period = 0.0025;
  EXPECT_THROW(Simulator(model_path("scene_obstacle.xml"), law, bad), Error);
}

TEST(Simulator, WeakRobotFallsAndTheTrialEndsCleanly) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  control::WholeBodyController controller(robot);
  control::add_balancing_tasks(robot, controller, robot.keyframe_qpos("stand"), false);
  controller.set_torque_limits(Eigen::VectorXd::Constant(robot.nu(), -0.05), Eigen::VectorXd::Constant(robot.nu(), 0.05));
  WholeBodyControlLaw law(controller);
  Simulator sim(model_path("icub_floating.xml"), law);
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
  WholeBodyControlLaw law(controller);
  Simulator sim(model_path("scene_heavy_weight.xml"), law);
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
  model::RobotModel robot = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  control::WholeBodyController controller{robot};
  WholeBodyControlLaw law{controller};
  std::unique_ptr<Simulator> sim;
  HoldingRobot() {
    control::add_fixed_base_reaching_tasks(robot, controller, robot.keyframe_qpos("home"));
    sim = std::make_unique<Simulator>(model_path("scene_obstacle.xml"), law);
    sim->reset("home");
  }
  int robot_index(const std::string& joint) const { return actuated_index(robot, joint); }
  double applied(const std::string& joint) const { return applied_motor_torque(sim->scene_model(), sim->scene_data(), joint); }
};

// A disturbance the simulator has never heard of, written outside it: one motor delivers
// `gain` times its command plus `offset`; it counts its calls and resets.
class TestMotorBias final : public Perturbation {
 public:
  TestMotorBias(int actuator, double gain, double offset) : actuator_(actuator), gain_(gain), offset_(offset) {}
  void on_torques(double time, std::span<double> torques) override {
    times.push_back(time);
    torques[static_cast<std::size_t>(actuator_)] = gain_ * torques[static_cast<std::size_t>(actuator_)] + offset_;
  }
  void reset() override { ++resets; }
  std::vector<double> times;
  int resets = 0;

 private:
  int actuator_;
  double gain_, offset_;
};

TEST(Simulator, ATorqueHookRegisteredFromOutsideChangesTheDeliveredTorque) {
  HoldingRobot r;
  const int j = r.robot_index("r_shoulder_pitch"), other = r.robot_index("r_elbow");
  auto& first = static_cast<TestMotorBias&>(r.sim->add_perturbation(std::make_unique<TestMotorBias>(j, 0.5, 0.0)));
  auto& second = static_cast<TestMotorBias&>(r.sim->add_perturbation(std::make_unique<TestMotorBias>(j, 1.0, 0.25)));
  EXPECT_EQ(r.sim->find_perturbation<TestMotorBias>(), &first);
  for (int k = 0; k < 5; ++k) {
    const double start = r.sim->time();
    const StepReport& s = r.sim->step();
    ASSERT_EQ(s.status, StepStatus::Ok) << s.message;
    // In the order added: halved, then offset; the report keeps the controller's own command.
    EXPECT_DOUBLE_EQ(r.applied("r_shoulder_pitch"), 0.5 * (*s.command)[j] + 0.25) << "period " << k;
    EXPECT_NEAR(r.applied("r_elbow"), (*s.command)[other], 1e-12);  // other motors untouched
    EXPECT_DOUBLE_EQ(first.times.back(), start);  // at the start of the period
  }
  EXPECT_EQ(first.times.size(), 5u);
  EXPECT_EQ(second.times.size(), 5u);
  r.sim->reset("home");
  EXPECT_EQ(first.resets, 1);
  EXPECT_EQ(second.resets, 1);
  EXPECT_THROW(r.sim->add_perturbation(nullptr), Error);
}

// A force hook runs before every physics step, at that step's time, on the scene's own data.
class TestLift final : public Perturbation {
 public:
  explicit TestLift(int body) : body_(body) {}
  void before_physics(double time, mjData& data) override {
    times.push_back(time);
    data.xfrc_applied[6 * body_ + 2] = 2.0;
  }
  std::vector<double> times;

 private:
  int body_;
};

TEST(Simulator, AForceHookRunsBeforeEveryPhysicsStep) {
  HoldingRobot r;
  const int hand = r.sim->scene_body("r_hand");
  auto& lift = static_cast<TestLift&>(r.sim->add_perturbation(std::make_unique<TestLift>(hand)));
  ASSERT_EQ(r.sim->step().status, StepStatus::Ok);
  ASSERT_EQ(lift.times.size(), static_cast<std::size_t>(r.sim->physics_steps_per_control()));
  const double dt = r.sim->scene_model()->opt.timestep;
  for (std::size_t i = 0; i < lift.times.size(); ++i) EXPECT_NEAR(lift.times[i], dt * static_cast<double>(i), 1e-12);
  EXPECT_EQ(r.sim->scene_data()->xfrc_applied[6 * hand + 2], 2.0);
}

// Any controller behind the simulator's ControlLaw: here one that commands zero torque (the
// fixed robot sags under gravity), and one that throws (the trial ends as a controller failure).
class ZeroTorque final : public ControlLaw {
 public:
  ZeroTorque(const model::RobotModel& robot, bool fails) : robot_(robot), zero_(Eigen::VectorXd::Zero(robot.nu())), fails_(fails) {}
  const model::RobotModel& model() const override { return robot_; }
  const Eigen::VectorXd& command(const control::RobotState&, double) override {
    if (fails_) throw Error("no torque today");
    return zero_;
  }

 private:
  const model::RobotModel& robot_;
  Eigen::VectorXd zero_;
  bool fails_;
};

TEST(Simulator, StepsAnyControlLaw) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  ZeroTorque limp(robot, false), broken(robot, true);
  Simulator sim(model_path("scene_obstacle.xml"), limp);
  sim.reset("home");
  const Eigen::VectorXd start = sim.robot_state().qpos;
  const StepReport& r = sim.run(0.2);
  ASSERT_EQ(r.status, StepStatus::Ok) << r.message;
  for (int a = 0; a < sim.scene_model()->nu; ++a) EXPECT_EQ(sim.scene_data()->ctrl[a], 0.0);
  EXPECT_GT((sim.robot_state().qpos - start).norm(), 1e-3);  // it sagged
  Simulator failing(model_path("scene_obstacle.xml"), broken);
  failing.reset("home");
  const StepReport& f = failing.step();
  EXPECT_EQ(f.status, StepStatus::ControllerFailure);
  EXPECT_EQ(f.message, "controller: no torque today");
  EXPECT_EQ(f.command, nullptr);
}

}  // namespace
}  // namespace wbtune::simulation
