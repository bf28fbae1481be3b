// Closed-loop behaviour in MuJoCo: tracking on the fixed-base robot, balance on the floating
// robot (standing, reaching, with a payload). Torque limits are checked at every control step.
// (Push recovery, which needs the push disturbance, is tested in tests/scenario.)
#include "closed_loop_setup.hpp"

#include <cmath>

namespace wbtune::simulation {
namespace {

using testing::expect_torques_within_limits;
using testing::model_path;

TEST(ClosedLoop, FixedBaseHandRisesTwentyFiveCentimetres) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  control::WholeBodyController controller(robot);
  const Eigen::VectorXd home = robot.keyframe_qpos("home");
  const control::FixedBaseReachingTasks tasks = control::add_fixed_base_reaching_tasks(robot, controller, home);
  WholeBodyControlLaw law(controller);
  Simulator sim(model_path("scene_obstacle.xml"), law);
  sim.reset("home");
  const Eigen::Vector3d start = tasks.hand->reference_position();
  const Eigen::Vector3d rise(0.0, 0.0, 0.25);
  const double duration = 2.5;
  double squared_error = 0.0;
  int samples = 0;
  const StepReport& last = sim.run(
      duration + 0.5,
      [&](double t) {
        const control::BlendSample b = control::minimum_jerk(t, duration);
        tasks.hand->set_reference(start + b.s * rise, b.ds * rise, b.dds * rise);
      },
      [&](const StepReport& r) {
        expect_torques_within_limits(controller, r);
        const control::ControlOutput& c = *law.last_output();
        EXPECT_EQ(c.mode, control::ControlMode::Optimal) << c.message;
        squared_error += c.tasks[2].error.squaredNorm();
        ++samples;
        return true;
      });
  ASSERT_EQ(last.status, StepStatus::Ok) << last.message;
  const double rms = std::sqrt(squared_error / samples);
  RecordProperty("hand_rms_error_m", std::to_string(rms));
  std::printf("fixed base: hand RMS tracking error %.3f mm over %d steps\n", 1e3 * rms, samples);
  EXPECT_LT(rms, 0.005);
  // The hand really got there (not only small errors along the way).
  EXPECT_LT((tasks.hand->position() - (start + rise)).norm(), 0.01);
}

TEST(ClosedLoop, JointLimitBoundsStopAJointAtItsLimit) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  control::WholeBodyController controller(robot);
  const Eigen::VectorXd home = robot.keyframe_qpos("home");
  control::add_fixed_base_reaching_tasks(robot, controller, home);
  // A posture target far past the elbow's upper limit, pulled hard.
  auto& elbow = controller.add_task(std::make_unique<control::PostureTask>(
      robot, "elbow", std::vector<std::string>{"r_elbow"}, 100.0));
  elbow.set_reference(Eigen::VectorXd::Constant(1, 3.0));
  controller.task("right_hand").set_weight(0.0);
  WholeBodyControlLaw law(controller);
  Simulator sim(model_path("scene_obstacle.xml"), law);
  sim.reset("home");
  const int dof = robot.joint_dof("r_elbow");
  const double upper = robot.position_upper()[dof];
  const int scene_qpos = sim.scene_model()->jnt_qposadr[mj_name2id(sim.scene_model(), mjOBJ_JOINT, "r_elbow")];
  double highest = -1e9;
  const StepReport& last = sim.run(1.5, {}, [&](const StepReport& r) {
    expect_torques_within_limits(controller, r);
    EXPECT_EQ(law.last_output()->mode, control::ControlMode::Optimal) << law.last_output()->message;
    highest = std::max(highest, sim.scene_data()->qpos[scene_qpos]);
    return true;
  });
  ASSERT_EQ(last.status, StepStatus::Ok) << last.message;
  std::printf("elbow driven past its limit: highest %.4f rad, limit %.4f rad\n", highest, upper);
  EXPECT_LE(highest, upper + 1e-3);
  EXPECT_GT(highest, upper - 0.05);  // it did go to the limit
}

struct BalanceRun {
  double max_com_error = 0.0;
  double hand_rms = 0.0;
  double max_foot_slip = 0.0;
  double final_com_error = 0.0;
  StepStatus status = StepStatus::Ok;
  std::string message;
};

// Standing on both feet for `duration`; optional hand reach (forward `reach` m over 2 s).
BalanceRun balance(double duration, const Eigen::Vector3d& reach, const std::string& scene = "icub_floating.xml",
                   bool compensate_payload = false) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  control::WholeBodyController controller(robot);
  const Eigen::VectorXd stand = robot.keyframe_qpos("stand");
  const bool with_hand = reach.norm() > 0.0;
  const control::BalancingTasks tasks = control::add_balancing_tasks(robot, controller, stand, with_hand);
  WholeBodyControlLaw law(controller);
  Simulator sim(model_path(scene), law);
  sim.reset("stand");
  if (compensate_payload) {
    // The cube's centre in the hand frame, read from the scene at the keyframe.
    const mjModel* sm = sim.scene_model();
    const mjData* sd = sim.scene_data();
    const int site = mj_name2id(sm, mjOBJ_SITE, "r_hand"), cube = mj_name2id(sm, mjOBJ_BODY, "payload");
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(sd->site_xmat + 9 * site);
    const Eigen::Vector3d offset = rotation.transpose() * (Eigen::Map<const Eigen::Vector3d>(sd->xipos + 3 * cube) -
                                                           Eigen::Map<const Eigen::Vector3d>(sd->site_xpos + 3 * site));
    controller.set_payload("r_hand", offset, sm->body_mass[cube]);
  }
  const Eigen::Vector3d hand_start = with_hand ? tasks.hand->reference_position() : Eigen::Vector3d::Zero();
  const mjModel* m = sim.scene_model();
  const int left = mj_name2id(m, mjOBJ_SITE, "l_sole"), right = mj_name2id(m, mjOBJ_SITE, "r_sole");
  const Eigen::Vector3d left0 = Eigen::Map<const Eigen::Vector3d>(sim.scene_data()->site_xpos + 3 * left);
  const Eigen::Vector3d right0 = Eigen::Map<const Eigen::Vector3d>(sim.scene_data()->site_xpos + 3 * right);
  BalanceRun out;
  double squared_hand = 0.0;
  int samples = 0;
  const StepReport& last = sim.run(
      duration,
      [&](double t) {
        if (!with_hand) return;
        const control::BlendSample b = control::minimum_jerk(t - 0.5, 2.0);
        tasks.hand->set_reference(hand_start + b.s * reach, b.ds * reach, b.dds * reach);
      },
      [&](const StepReport& r) {
        expect_torques_within_limits(controller, r);
        const control::ControlOutput& c = *law.last_output();
        // CoM task is the first task added by add_balancing_tasks.
        out.final_com_error = c.tasks[0].error.cwiseAbs().maxCoeff();
        out.max_com_error = std::max(out.max_com_error, out.final_com_error);
        if (with_hand) {
          for (std::size_t i = 0; i < c.tasks.size(); ++i)
            if (c.tasks[i].name == "right_hand") squared_hand += c.tasks[i].error.squaredNorm();
          ++samples;
        }
        const Eigen::Vector3d l = Eigen::Map<const Eigen::Vector3d>(sim.scene_data()->site_xpos + 3 * left);
        const Eigen::Vector3d rr = Eigen::Map<const Eigen::Vector3d>(sim.scene_data()->site_xpos + 3 * right);
        out.max_foot_slip = std::max({out.max_foot_slip, (l - left0).head<2>().norm(), (rr - right0).head<2>().norm()});
        return true;
      });
  out.status = last.status;
  out.message = last.message;
  out.hand_rms = samples > 0 ? std::sqrt(squared_hand / samples) : 0.0;
  return out;
}

TEST(ClosedLoop, FloatingBaseStandsTwentySeconds) {
  const BalanceRun run = balance(20.0, Eigen::Vector3d::Zero());
  ASSERT_EQ(run.status, StepStatus::Ok) << run.message;
  std::printf("standing 20 s: max CoM x-y error %.4f mm, max foot slip %.3f mm\n", 1e3 * run.max_com_error,
              1e3 * run.max_foot_slip);
  EXPECT_LT(run.max_com_error, 0.005);
  EXPECT_LT(run.max_foot_slip, 0.005);
}

TEST(ClosedLoop, FloatingBaseReachesForwardWhileBalancing) {
  const BalanceRun run = balance(3.5, Eigen::Vector3d(0.10, 0.0, 0.0));
  ASSERT_EQ(run.status, StepStatus::Ok) << run.message;
  std::printf("reach 10 cm: hand RMS error %.3f mm, max CoM x-y error %.3f mm, foot slip %.3f mm\n",
              1e3 * run.hand_rms, 1e3 * run.max_com_error, 1e3 * run.max_foot_slip);
  EXPECT_LT(run.hand_rms, 0.01);
  EXPECT_LT(run.max_com_error, 0.01);
}

}  // namespace
}  // namespace wbtune::simulation

namespace wbtune::simulation {
namespace {

// The heavy-weight scene: the robot model does not contain the 1 kg cube in the hand. Without
// compensation the hand sags by several centimetres (the task feedback alone must hold the
// weight); with the payload's weight as a known force the error drops by more than half. What
// remains comes mostly from the wrist motors (0.45-0.65 N m limits), too weak to hold 1 kg a
// few centimetres off the wrist axes (iCub's arm payload is about 0.5 kg).
TEST(ClosedLoop, FloatingBaseReachesWithAPayload) {
  const BalanceRun unmodelled = balance(3.5, Eigen::Vector3d(0.10, 0.0, 0.0), "scene_heavy_weight.xml", false);
  ASSERT_EQ(unmodelled.status, StepStatus::Ok) << unmodelled.message;
  const BalanceRun compensated = balance(3.5, Eigen::Vector3d(0.10, 0.0, 0.0), "scene_heavy_weight.xml", true);
  ASSERT_EQ(compensated.status, StepStatus::Ok) << compensated.message;
  for (const BalanceRun* run : {&unmodelled, &compensated})
    std::printf("reach 10 cm with 1 kg payload (%s): hand RMS error %.3f mm, max CoM x-y error %.3f mm, foot slip %.3f mm\n",
                run == &unmodelled ? "unmodelled" : "compensated", 1e3 * run->hand_rms, 1e3 * run->max_com_error,
                1e3 * run->max_foot_slip);
  EXPECT_LT(unmodelled.max_foot_slip, 0.01);
  EXPECT_LT(compensated.max_foot_slip, 0.01);
  EXPECT_LT(compensated.hand_rms, 0.5 * unmodelled.hand_rms);
}

}  // namespace
}  // namespace wbtune::simulation
