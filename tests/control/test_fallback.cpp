// Failure handling: a QP that cannot be solved must still give a finite, admissible torque and
// say so; bad inputs are errors, not NaN.
#include "test_helpers.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/posture_task.hpp"
#include "wbtune/control/whole_body_controller.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wbtune::control {
namespace {

using testing::model_path;

// The right shoulder pitch rushes towards its upper limit while its motor may give only 0.2 N m:
// stopping before the limit needs far more deceleration than that torque can produce.
RobotState rushing_elbow(const model::RobotModel& model) {
  RobotState state{model.keyframe_qpos("home"), Eigen::VectorXd::Zero(model.nv())};
  const int dof = model.joint_dof("r_shoulder_pitch");
  state.qpos[model.joint_qpos("r_shoulder_pitch")] = model.position_upper()[dof] - 0.01;
  state.qvel[dof] = 10.0;
  return state;
}

void limit_torques(const model::RobotModel& model, WholeBodyController& controller, double limit) {
  controller.set_torque_limits(Eigen::VectorXd::Constant(model.nu(), -limit), Eigen::VectorXd::Constant(model.nu(), limit));
}

void expect_admissible(const WholeBodyController& controller, const ControlOutput& out) {
  ASSERT_TRUE(out.tau.allFinite());
  ASSERT_TRUE(out.qdd.allFinite());
  for (int j = 0; j < out.tau.size(); ++j) {
    EXPECT_GE(out.tau[j], controller.torque_lower()[j]);
    EXPECT_LE(out.tau[j], controller.torque_upper()[j]);
  }
}

TEST(Fallback, InfeasibleQpIsSolvedSoftened) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  WholeBodyController controller(model);
  controller.add_task(make_full_posture_task(model, 5.0)).set_weight(1e-4);
  limit_torques(model, controller, 0.2);
  const ControlOutput& out = controller.compute(rushing_elbow(model), 0.0);
  EXPECT_NE(out.qp_status, qp::QpStatus::Optimal);
  EXPECT_EQ(out.mode, ControlMode::Softened) << out.message;
  EXPECT_FALSE(out.message.empty());
  expect_admissible(controller, out);
  // The same state with the real limits is fine.
  limit_torques(model, controller, 1e6);
  EXPECT_EQ(controller.compute(rushing_elbow(model), 0.0).mode, ControlMode::Optimal);
}

// The solver speaks of x[i] and rows of C; the controller's message must say which joint,
// actuator, contact or constraint that is.
TEST(Fallback, InfeasibleQpMessageNamesTheJointAndConstraint) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  WholeBodyController controller(model);
  controller.add_task(make_full_posture_task(model, 5.0)).set_weight(1e-4);
  limit_torques(model, controller, 0.2);
  const ControlOutput& out = controller.compute(rushing_elbow(model), 0.0);
  ASSERT_EQ(out.qp_status, qp::QpStatus::Infeasible) << out.message;
  // The dual method reports the constraint it failed to add (here a joint-limit bound or a
  // torque limit of some joint whose 0.2 N m cannot hold it): it must be named.
  bool named = false;
  for (const std::string& joint : model.actuated_joint_names())
    named = named || out.message.find("joint-limit bound on the acceleration of joint " + joint + " (") != std::string::npos ||
            out.message.find("the torque limit of " + joint + "]") != std::string::npos;
  EXPECT_TRUE(named) << out.message;
  EXPECT_EQ(out.message.find("x["), std::string::npos) << out.message;
}

// On both feet, a minimum normal force of 2 kN per point cannot be pushed with 1 N m leg motors.
TEST(Fallback, InfeasibleContactQpMessageNamesTheContactOrTorqueRow) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  WholeBodyController controller(model);
  controller.add_task(make_full_posture_task(model, 5.0)).set_weight(1e-4);
  ContactParameters pushing;
  pushing.min_normal_force = 2000.0;
  controller.add_sole_contacts(pushing);
  limit_torques(model, controller, 1.0);
  const ControlOutput& out = controller.compute({model.keyframe_qpos("stand"), Eigen::VectorXd::Zero(model.nv())}, 0.0);
  ASSERT_EQ(out.qp_status, qp::QpStatus::Infeasible) << out.message;
  const bool names_row = out.message.find("the torque limit of ") != std::string::npos ||
                         out.message.find("the minimum normal force of contact ") != std::string::npos ||
                         out.message.find("friction cone face ") != std::string::npos ||
                         out.message.find("' of contact ") != std::string::npos;
  EXPECT_TRUE(names_row) << out.message;
  EXPECT_EQ(out.message.find("x["), std::string::npos) << out.message;
  expect_admissible(controller, out);
}

// Every index the formulation can be asked about has words (no "row 12" left alone).
TEST(Fallback, EveryRowAndVariableHasWords) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  for (const Variant variant : {Variant::Reduced, Variant::Explicit}) {
    WholeBodyFormulation formulation(model, variant);
    SoleContact left(model, "left_sole", "l_sole"), right(model, "right_sole", "r_sole");
    const std::vector<const SoleContact*> contacts{&left, &right};
    qp::QpProblem problem;
    formulation.resize(model, contacts, ControllerSettings{}, problem);
    for (int i = 0; i < problem.variables(); ++i) {
      const std::string words = formulation.describe_variable(i);
      EXPECT_TRUE(words.rfind("the acceleration of ", 0) == 0 || words.rfind("the contact force ", 0) == 0) << words;
    }
    for (int r = 0; r < problem.A_eq.rows(); ++r) EXPECT_EQ(formulation.describe_equality_row(r).rfind("the ", 0), 0u);
    for (int r = 0; r < problem.C.rows(); ++r) {
      const std::string words = formulation.describe_inequality_row(r);
      EXPECT_EQ(words.find("inequality row"), std::string::npos) << words;
    }
    EXPECT_EQ(formulation.describe_inequality_row(0), "the torque limit of " + model.actuated_joint_names()[0]);
    EXPECT_EQ(formulation.describe_variable(problem.variables() - 1),
              "the contact force (world z) of point 3 of contact right_sole");
    const std::string explained = formulation.explain("lower bound of x[7] and upper side of row 0 of C");
    EXPECT_EQ(explained.find("x[7]"), std::string::npos) << explained;
    EXPECT_NE(explained.find("the torque limit of " + model.actuated_joint_names()[0]), std::string::npos) << explained;
  }
}

TEST(Fallback, SolverFailureGivesClampedGravityCompensation) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  ControllerSettings settings;
  settings.qp.max_iterations = 1;  // the solver cannot finish either problem
  WholeBodyController controller(model, settings);
  controller.add_task(make_full_posture_task(model, 5.0)).set_weight(1e-4);
  limit_torques(model, controller, 0.2);
  const RobotState state = rushing_elbow(model);
  const ControlOutput& out = controller.compute(state, 0.0);
  EXPECT_NE(out.qp_status, qp::QpStatus::Optimal);
  EXPECT_EQ(out.mode, ControlMode::SafeFallback) << out.message;
  expect_admissible(controller, out);
  // The joint is moving at 10 rad/s: the damping term brakes it, saturated at the limit.
  const int dof = model.joint_dof("r_shoulder_pitch");
  int actuator = -1;
  for (int j = 0; j < model.nu(); ++j)
    if (model.actuation_selection()(dof, j) != 0.0) actuator = j;
  ASSERT_GE(actuator, 0);
  EXPECT_DOUBLE_EQ(out.tau[actuator], -0.2);
}

TEST(Fallback, BadInputsAreErrors) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
  WholeBodyController controller(model);
  controller.add_task(make_full_posture_task(model, 5.0));
  EXPECT_THROW(controller.add_task(make_full_posture_task(model, 5.0)), Error);  // duplicate name
  RobotState state{model.keyframe_qpos("home"), Eigen::VectorXd::Zero(model.nv())};
  state.qvel[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(controller.compute(state, 0.0), Error);
  EXPECT_THROW(controller.set_torque_limits(Eigen::VectorXd::Constant(model.nu(), 1.0),
                                            Eigen::VectorXd::Constant(model.nu(), 2.0)),
               Error);
  EXPECT_THROW(controller.task("nothing"), Error);
  ControllerSettings bad;
  bad.limit_horizon = 0.0;
  EXPECT_THROW(WholeBodyController(model, bad), Error);
}

}  // namespace
}  // namespace wbtune::control
