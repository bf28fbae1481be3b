// The disturbances that act through the simulator's perturbation hooks, on a simulator of their
// own (no scenario file): a push's wrench in its window, world or body axes, pushes adding up;
// an actuator fault's scale, limit and delay on the torque that reaches the joint, faults
// composing on one joint, bad values rejected; a floating robot recovering from a chest push.
// Also: a disturbance type written only in this test reaches the torque path, with no
// simulator edit.
#include "../common/expect_error.hpp"
#include "../common/motor_torques.hpp"
#include "../simulation/icub_setups.hpp"
#include "wbtune/scenario/disturbances/actuator_fault.hpp"
#include "wbtune/scenario/disturbances/push.hpp"
#include "wbtune/simulation/simulator.hpp"
#include "wbtune/simulation/whole_body_control_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <span>

namespace wbtune::scenario {
namespace {

using simulation::StepReport;
using simulation::StepStatus;

std::string model_path(const std::string& file) { return std::string(WBTUNE_SOURCE_DIR) + "/models/" + file; }

// An iCub in a scene with its controller, reset to `keyframe`, ready for disturbances.
struct Rig {
  model::RobotModel robot;
  control::WholeBodyController controller{robot};
  simulation::WholeBodyControlLaw law{controller};
  std::unique_ptr<simulation::Simulator> sim;

  Rig(const std::string& description, const std::string& scene, const std::string& keyframe,
      simulation::SimulatorSettings settings = {})
      : robot(model::RobotModel::load_description(model_path(description))) {
    if (robot.floating_base())
      control::add_balancing_tasks(robot, controller, robot.keyframe_qpos(keyframe), false);
    else
      control::add_fixed_base_reaching_tasks(robot, controller, robot.keyframe_qpos(keyframe));
    sim = std::make_unique<simulation::Simulator>(model_path(scene), law, settings);
    sim->reset(keyframe);
  }
  // What a trial does with a disturbance: prepare, then start at the current time.
  void apply(const DisturbanceSpec& d) {
    TrialPreparation preparation{robot, *sim, controller};
    d.prepare(preparation);
    const std::map<std::string, Eigen::Vector3d> no_tasks;
    EXPECT_EQ(d.start(TrialStart{*sim, sim->time(), no_tasks}).get(), nullptr);
  }
  int robot_index(const std::string& joint) const { return actuated_index(robot, joint); }
  double applied(const std::string& joint) const { return applied_motor_torque(sim->scene_model(), sim->scene_data(), joint); }
};

// A fixed iCub holding its posture in the obstacle scene.
struct HoldingRobot : Rig {
  explicit HoldingRobot(simulation::SimulatorSettings settings = {})
      : Rig("icub_fixed.robot.yaml", "scene_obstacle.xml", "home", settings) {}
};

PushSpec push(const std::string& body, const Eigen::Vector3d& force, double time, double duration) {
  PushSpec p;
  p.body = body;
  p.force = force;
  p.time = time;
  p.duration = duration;
  return p;
}

ActuatorFaultSpec fault(const std::string& joint, double scale, double limit = std::numeric_limits<double>::infinity(),
                        int delay = 0) {
  ActuatorFaultSpec f;
  f.joints = {joint};
  f.torque_scale = scale;
  f.torque_limit = limit;
  f.delay_periods = delay;
  return f;
}

TEST(PushDisturbance, AppliesItsWrenchInItsWindowOnly) {
  simulation::SimulatorSettings settings;
  settings.control_period = 0.004;
  HoldingRobot r(settings);
  ASSERT_EQ(r.sim->physics_steps_per_control(), 4);
  r.apply(push("r_hand", Eigen::Vector3d(0.0, 0.0, 5.0), 0.006, 0.003));
  const int hand = r.sim->scene_body("r_hand");
  for (int k = 0; k < 4; ++k) {
    const StepReport& s = r.sim->step();
    ASSERT_EQ(s.status, StepStatus::Ok) << s.message;
    // The last physics step of period k started at 0.004 k + 0.003; the push covers [6, 9) ms.
    const double last_start = 0.004 * k + 0.003;
    const bool pushed = last_start >= 0.006 - 1e-12 && last_start < 0.009 - 1e-12;
    EXPECT_DOUBLE_EQ(r.sim->scene_data()->xfrc_applied[6 * hand + 2], pushed ? 5.0 : 0.0) << "period " << k;
  }
  HoldingRobot other;
  expect_error_mentioning([&] { other.apply(push("no_such_body", Eigen::Vector3d::UnitX(), 0.0, 1.0)); },
                          {"no body 'no_such_body'"});
  PushSpec endless = push("r_hand", Eigen::Vector3d::UnitX(), 0.0, 1.0);
  endless.force.x() = std::numeric_limits<double>::infinity();
  expect_error_mentioning([&] { other.apply(endless); }, {"push on 'r_hand'", "finite"});
}

TEST(PushDisturbance, PushesOnOneBodyAddUp) {
  HoldingRobot r;
  r.apply(push("r_hand", Eigen::Vector3d(0.0, 0.0, 5.0), 0.0, 1.0));
  r.apply(push("r_hand", Eigen::Vector3d(1.0, 0.0, 3.0), 0.0, 1.0));
  ASSERT_EQ(r.sim->step().status, StepStatus::Ok);
  const int hand = r.sim->scene_body("r_hand");
  EXPECT_DOUBLE_EQ(r.sim->scene_data()->xfrc_applied[6 * hand + 0], 1.0);
  EXPECT_DOUBLE_EQ(r.sim->scene_data()->xfrc_applied[6 * hand + 2], 8.0);
}

TEST(PushDisturbance, InBodyAxesTurnsWithTheBody) {
  HoldingRobot world, local;
  const Eigen::Vector3d force(0.0, 0.0, 3.0), torque(0.1, 0.0, 0.0);
  PushSpec p = push("r_hand", force, 0.0, 1.0);
  p.torque = torque;
  world.apply(p);
  p.body_axes = true;
  local.apply(p);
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

TEST(ActuatorFaultDisturbance, ScalesLimitsAndDelaysTheCommandedTorque) {
  HoldingRobot scaled, limited, delayed;
  scaled.apply(fault("r_shoulder_pitch", 0.5));
  limited.apply(fault("r_shoulder_pitch", 1.0, 0.2));
  delayed.apply(fault("r_shoulder_pitch", 1.0, std::numeric_limits<double>::infinity(), 3));
  const int j = scaled.robot_index("r_shoulder_pitch");
  std::vector<double> commanded;
  for (int k = 0; k < 8; ++k) {
    const StepReport& s = scaled.sim->step();
    ASSERT_EQ(s.status, StepStatus::Ok) << s.message;
    EXPECT_NEAR(scaled.applied("r_shoulder_pitch"), 0.5 * (*s.command)(j), 1e-9);
    const StepReport& l = limited.sim->step();
    EXPECT_LE(std::abs(limited.applied("r_shoulder_pitch")), 0.2 + 1e-12);
    EXPECT_NEAR(limited.applied("r_shoulder_pitch"), std::clamp((*l.command)(j), -0.2, 0.2), 1e-9);
    const StepReport& d = delayed.sim->step();
    commanded.push_back((*d.command)(j));
    // Nothing arrives for 3 periods, then the command of 3 periods before.
    EXPECT_NEAR(delayed.applied("r_shoulder_pitch"), k < 3 ? 0.0 : commanded[static_cast<std::size_t>(k - 3)], 1e-9);
  }
  // The holding torque against gravity is well above the limit: the limit really clipped.
  EXPECT_GT(std::abs(commanded.back()), 0.2);
  // A reset forgets the commands on their way: nothing arrives for 3 periods again.
  delayed.sim->reset("home");
  delayed.sim->step();
  EXPECT_EQ(delayed.applied("r_shoulder_pitch"), 0.0);
}

TEST(ActuatorFaultDisturbance, FaultsOnOneJointCompose) {
  HoldingRobot r;
  r.apply(fault("r_shoulder_pitch", 0.5, 1.0, 1));
  r.apply(fault("r_shoulder_pitch", 0.5, 0.3, 1));
  const int j = r.robot_index("r_shoulder_pitch");
  std::vector<double> commanded;
  for (int k = 0; k < 5; ++k) {
    const StepReport& s = r.sim->step();
    ASSERT_EQ(s.status, StepStatus::Ok) << s.message;
    commanded.push_back((*s.command)(j));
    // Scales multiply, the lowest limit holds, delays add.
    const double expected = k < 2 ? 0.0 : std::clamp(0.25 * commanded[static_cast<std::size_t>(k - 2)], -0.3, 0.3);
    EXPECT_NEAR(r.applied("r_shoulder_pitch"), expected, 1e-9) << "period " << k;
  }
}

TEST(ActuatorFaultDisturbance, RejectsUnknownJointsAndBadValues) {
  HoldingRobot r;
  expect_error_mentioning([&] { r.apply(fault("r_shoulder_pich", 0.5)); },
                          {"'r_shoulder_pich' is not an actuated joint", "r_shoulder_pitch"});
  expect_error_mentioning([&] { r.apply(fault("r_shoulder_pitch", 0.0)); }, {"r_shoulder_pitch", "torque_scale"});
  expect_error_mentioning([&] { r.apply(fault("r_shoulder_pitch", 1.5)); }, {"r_shoulder_pitch", "torque_scale"});
  expect_error_mentioning([&] { r.apply(fault("r_shoulder_pitch", 1.0, 0.0)); }, {"r_shoulder_pitch", "torque_limit"});
  expect_error_mentioning([&] { r.apply(fault("r_shoulder_pitch", 1.0, 1.0, -1)); }, {"r_shoulder_pitch", "delay"});
}

// A disturbance type that exists only here: a motor that delivers a fixed torque whatever it is
// told. It registers its own perturbation; neither the simulator nor the registry knows it.
class StuckMotorSpec final : public DisturbanceSpec {
 public:
  std::string joint;
  double torque = 0.0;

  std::unique_ptr<DisturbanceSpec> clone() const override { return std::make_unique<StuckMotorSpec>(*this); }
  std::string type() const override { return "stuck_motor (test)"; }
  void prepare(TrialPreparation& trial) const override {
    const auto& names = trial.robot.actuated_joint_names();
    const auto j = static_cast<std::size_t>(std::find(names.begin(), names.end(), joint) - names.begin());
    trial.sim.add_perturbation(std::make_unique<Stuck>(j, torque));
  }

 private:
  struct Stuck final : simulation::Perturbation {
    Stuck(std::size_t j, double tau) : actuator(j), torque(tau) {}
    void on_torques(double, std::span<double> torques) override { torques[actuator] = torque; }
    std::size_t actuator;
    double torque;
  };
};

TEST(CustomDisturbance, ReachesTheTorquePathWithoutASimulatorEdit) {
  HoldingRobot r;
  StuckMotorSpec stuck;
  stuck.joint = "r_elbow";
  stuck.torque = 0.125;
  r.apply(stuck);
  r.apply(fault("r_elbow", 0.5));  // after it on the torque path: halves the stuck torque
  const int elbow = r.robot_index("r_elbow");
  for (int k = 0; k < 3; ++k) {
    const StepReport& s = r.sim->step();
    ASSERT_EQ(s.status, StepStatus::Ok) << s.message;
    EXPECT_NE((*s.command)(elbow), 0.125);  // the controller still commands its own torque
    EXPECT_NEAR(r.applied("r_elbow"), 0.0625, 1e-12);
    EXPECT_NEAR(r.applied("r_shoulder_pitch"), (*s.command)(r.robot_index("r_shoulder_pitch")), 1e-9);
  }
}

// The floating iCub standing on both feet, pushed at the chest with 30 N for 0.1 s at 0.5 s.
TEST(PushDisturbance, FloatingBaseRecoversFromChestPush) {
  Rig r("icub_floating.robot.yaml", "icub_floating.xml", "stand");
  r.apply(push("chest", Eigen::Vector3d(30.0, 0.0, 0.0), 0.5, 0.1));
  const mjModel* m = r.sim->scene_model();
  const mjData* d = r.sim->scene_data();
  const int left = mj_name2id(m, mjOBJ_SITE, "l_sole"), right = mj_name2id(m, mjOBJ_SITE, "r_sole");
  const Eigen::Vector3d left0 = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * left);
  const Eigen::Vector3d right0 = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * right);
  double max_com_error = 0.0, final_com_error = 0.0, max_foot_slip = 0.0;
  const StepReport& last = r.sim->run(3.6, {}, [&](const StepReport&) {
    // The CoM task is the first task added by add_balancing_tasks.
    final_com_error = r.law.last_output()->tasks[0].error.cwiseAbs().maxCoeff();
    max_com_error = std::max(max_com_error, final_com_error);
    const Eigen::Vector3d l = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * left);
    const Eigen::Vector3d rr = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * right);
    max_foot_slip = std::max({max_foot_slip, (l - left0).head<2>().norm(), (rr - right0).head<2>().norm()});
    return true;
  });
  ASSERT_EQ(last.status, StepStatus::Ok) << last.message;
  std::printf("30 N push: max CoM x-y error %.3f mm, final %.3f mm, max foot slip %.3f mm\n", 1e3 * max_com_error,
              1e3 * final_com_error, 1e3 * max_foot_slip);
  EXPECT_GT(max_com_error, 2.0 * final_com_error);  // the push was felt ...
  EXPECT_LT(max_foot_slip, 0.01);
  EXPECT_LT(final_com_error, 0.005);  // ... and the CoM is back over its reference 3 s after it
}

}  // namespace
}  // namespace wbtune::scenario
