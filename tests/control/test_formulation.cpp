// The QP solution must satisfy the physics it was built from, checked with quantities
// computed independently of the formulation (point Jacobians from the model layer):
//   M qdd + h - passive = S tau + sum_points J_p' f_p   (all nv rows)
//   sole frame acceleration J qdd + drift = 0, friction cones, torque limits.
#include "test_helpers.hpp"
#include "wbtune/control/com_task.hpp"
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/posture_task.hpp"
#include "wbtune/control/whole_body_controller.hpp"

#include <gtest/gtest.h>

namespace wbtune::control {
namespace {

using testing::displaced;
using testing::model_path;
using testing::random_vector;

void add_standard_tasks(const model::RobotModel& model, WholeBodyController& controller, const Eigen::VectorXd& key) {
  auto& posture = controller.add_task(make_full_posture_task(model, 5.0));
  posture.set_weight(1e-4);
  posture.set_reference_from_qpos(key);
  auto& hand = controller.add_task(
      std::make_unique<PositionTask>(model, "hand", "r_hand", Eigen::Vector3d(0.05, 0, 0), "xyz", 70.0));
  hand.set_weight(0.05);
  model::RobotData data(model);
  model::set_state(model, data, key, Eigen::VectorXd::Zero(model.nv()));
  model::update(model, data);
  hand.set_reference(model::point_position(model, data, hand.frame(), hand.offset()) + Eigen::Vector3d(0.1, 0, 0.05));
  if (model.floating_base()) {
    auto& com = controller.add_task(std::make_unique<ComTask>(model, "xy", 50.0));
    com.set_reference(model::com_position(model, data));
  }
}

class FloatingFormulation : public ::testing::TestWithParam<bool> {};

TEST_P(FloatingFormulation, SolutionSatisfiesDynamicsAndContacts) {
  const model::RobotModel model = model::RobotModel::load(model_path("icub_floating.xml"));
  ControllerSettings settings;
  settings.reduce_contact_chains = GetParam();
  WholeBodyController controller(model, settings);
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  add_standard_tasks(model, controller, key);
  controller.add_sole_contacts();
  std::mt19937 rng(21);
  for (int trial = 0; trial < 3; ++trial) {
    RobotState state{displaced(model, key, random_vector(rng, model.nv(), 0.02)), random_vector(rng, model.nv(), 0.2)};
    const ControlOutput& out = controller.compute(state, 0.0);
    ASSERT_EQ(out.mode, ControlMode::Optimal) << out.message;
    ASSERT_EQ(out.formulation, GetParam() ? Variant::Reduced : Variant::Explicit);
    ASSERT_EQ(out.contact_forces.size(), 3 * 8);

    model::RobotData data(model);
    model::set_state(model, data, state.qpos, state.qvel);
    model::update(model, data);
    Eigen::VectorXd residual = data.mass_matrix * out.qdd + data.bias_forces - data.passive_forces -
                               model.actuation_selection() * out.tau;
    int point = 0;
    double total_normal = 0.0;
    for (const auto& contact : controller.contacts()) {
      model::Matrix6X J(6, model.nv());
      model::frame_jacobian(model, data, contact->frame(), Eigen::Vector3d::Zero(), J);
      const model::Vector6 sole_acceleration = J * out.qdd + model::frame_drift(model, data, contact->frame());
      EXPECT_LT(sole_acceleration.norm(), 1e-8) << contact->name();
      const Eigen::Vector3d normal = model::frame_pose(model, data, contact->frame()).rotation.col(2);
      for (const Eigen::Vector3d& offset : contact->points()) {
        model::frame_jacobian(model, data, contact->frame(), offset, J);
        const Eigen::Vector3d f = out.contact_forces.segment<3>(3 * point);
        residual -= J.topRows(3).transpose() * f;
        const double fn = f.dot(normal);
        EXPECT_GE(fn, -1e-8);
        EXPECT_LE((f - fn * normal).norm(), 1.0 * fn + 1e-8);
        total_normal += fn;
        ++point;
      }
    }
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8) << residual.transpose();
    // Standing still-ish: the feet carry roughly the robot's weight.
    EXPECT_NEAR(total_normal / (model::total_mass(model) * 9.81), 1.0, 0.3);
    for (int j = 0; j < model.nu(); ++j) {
      EXPECT_GE(out.tau[j], model.torque_lower()[j]);
      EXPECT_LE(out.tau[j], model.torque_upper()[j]);
    }
    // Explicit: all accelerations and forces, base rows + 6 per sole as equalities; Reduced:
    // the 12 leg accelerations and the 12 sole rows are substituted away.
    const qp::QpProblem& qp = controller.last_problem();
    EXPECT_EQ(qp.variables(), GetParam() ? model.nv() - 12 + 24 : model.nv() + 24);
    EXPECT_EQ(qp.A_eq.rows(), GetParam() ? 6 : 6 + 12);
  }
}

INSTANTIATE_TEST_SUITE_P(ReducedAndExplicit, FloatingFormulation, ::testing::Bool());

TEST(Formulation, ReducedAndExplicitQpsHaveTheSameOptimum) {
  const model::RobotModel model = model::RobotModel::load(model_path("icub_floating.xml"));
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  ControllerSettings explicit_settings;
  explicit_settings.reduce_contact_chains = false;
  WholeBodyController reduced(model), full(model, explicit_settings);
  for (WholeBodyController* c : {&reduced, &full}) {
    add_standard_tasks(model, *c, key);
    c->add_sole_contacts();
  }
  std::mt19937 rng(8);
  for (int trial = 0; trial < 3; ++trial) {
    RobotState state{displaced(model, key, random_vector(rng, model.nv(), 0.03)), random_vector(rng, model.nv(), 0.3)};
    const ControlOutput& a = reduced.compute(state, 0.0);
    const ControlOutput& b = full.compute(state, 0.0);
    ASSERT_EQ(a.mode, ControlMode::Optimal);
    ASSERT_EQ(b.mode, ControlMode::Optimal);
    // Same strictly convex problem in other coordinates: same optimum, up to the conditioning
    // of the tiny force regularisation.
    EXPECT_LT((a.qdd - b.qdd).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + b.qdd.cwiseAbs().maxCoeff()));
    EXPECT_LT((a.tau - b.tau).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + b.tau.cwiseAbs().maxCoeff()));
  }
}

// Along a smooth sequence of states (one control step apart) the solver mostly reuses the
// previous active set directly, falls back to the dual method when the set changes, and the
// commands equal those of a controller whose solver always starts cold.
TEST(Formulation, DirectWarmStartGivesTheColdSolversCommands) {
  for (const char* file : {"icub_floating.xml", "icub_fixed.xml"}) {
    SCOPED_TRACE(file);
    const model::RobotModel model = model::RobotModel::load(model_path(file));
    const Eigen::VectorXd key = model.keyframe_qpos(model.floating_base() ? "stand" : "home");
    ControllerSettings cold_settings;
    cold_settings.qp.warm_start = false;
    WholeBodyController warm(model), cold(model, cold_settings);
    for (WholeBodyController* c : {&warm, &cold}) {
      add_standard_tasks(model, *c, key);
      if (model.floating_base()) c->add_sole_contacts();
    }
    std::mt19937 rng(9);
    const Eigen::VectorXd velocity = random_vector(rng, model.nv(), 0.3);
    int direct = 0;
    for (int step = 0; step < 6; ++step) {
      const RobotState state{displaced(model, key, 0.01 * step * velocity), velocity};
      const ControlOutput& a = warm.compute(state, 0.01 * step);
      const ControlOutput& b = cold.compute(state, 0.01 * step);
      ASSERT_EQ(a.mode, ControlMode::Optimal) << a.message;
      ASSERT_EQ(b.mode, ControlMode::Optimal) << b.message;
      EXPECT_FALSE(b.qp_direct_warm_start);
      if (step > 0) direct += a.qp_direct_warm_start;
      if (step > 0 && b.qp_iterations > 0) {
        EXPECT_LT(a.qp_iterations, b.qp_iterations) << "step " << step;
      }
      EXPECT_LT((a.tau - b.tau).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + b.tau.cwiseAbs().maxCoeff())) << "step " << step;
      EXPECT_LT((a.qdd - b.qdd).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + b.qdd.cwiseAbs().maxCoeff())) << "step " << step;
    }
    // (The floating robot's QPs have 13-24 active constraints here and the set changes once.)
    EXPECT_GE(direct, 3) << "most steps after the first should reuse the active set";
  }
}

TEST(Formulation, FixedBaseTorqueIsInverseDynamics) {
  const model::RobotModel model = model::RobotModel::load(model_path("icub_fixed.xml"));
  ASSERT_FALSE(model.floating_base());
  WholeBodyController controller(model);
  const Eigen::VectorXd key = model.keyframe_qpos("home");
  add_standard_tasks(model, controller, key);
  std::mt19937 rng(5);
  RobotState state{displaced(model, key, random_vector(rng, model.nv(), 0.05)), random_vector(rng, model.nv(), 0.3)};
  const ControlOutput& out = controller.compute(state, 0.0);
  ASSERT_EQ(out.mode, ControlMode::Optimal) << out.message;
  EXPECT_EQ(out.contact_forces.size(), 0);
  model::RobotData data(model);
  model::set_state(model, data, state.qpos, state.qvel);
  model::update(model, data);
  const Eigen::VectorXd residual =
      data.mass_matrix * out.qdd + data.bias_forces - data.passive_forces - model.actuation_selection() * out.tau;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8);
  // The hand task pulls the hand towards its reference: its acceleration has a positive
  // component along the error (the hand rows dominate the tiny posture weight).
  const Task& hand = controller.task("hand");
  const Eigen::VectorXd hand_acceleration = hand.matrix() * out.qdd - (hand.vector() - hand.kp() * hand.error() -
                                                                       hand.kd() * hand.error_rate());
  EXPECT_GT(hand_acceleration.dot(hand.error()), 0.0);
}

TEST(Formulation, KnownForceEntersTheDynamics) {
  const model::RobotModel model = model::RobotModel::load(model_path("icub_floating.xml"));
  WholeBodyController controller(model);
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  add_standard_tasks(model, controller, key);
  controller.add_sole_contacts();
  const Eigen::Vector3d offset(0.0, 0.0, 0.04);
  controller.set_payload("r_hand", offset, 1.0);
  const RobotState state{key, Eigen::VectorXd::Zero(model.nv())};
  const ControlOutput& out = controller.compute(state, 0.0);
  ASSERT_EQ(out.mode, ControlMode::Optimal);
  model::RobotData data(model);
  model::set_state(model, data, state.qpos, state.qvel);
  model::update(model, data);
  model::Matrix6X J(6, model.nv());
  model::frame_jacobian(model, data, model.frame("r_hand"), offset, J);
  Eigen::VectorXd residual = data.mass_matrix * out.qdd + data.bias_forces - data.passive_forces -
                             model.actuation_selection() * out.tau - J.topRows(3).transpose() * Eigen::Vector3d(0, 0, -9.81);
  int point = 0;
  double normal = 0.0;
  for (const auto& contact : controller.contacts())
    for (const Eigen::Vector3d& p : contact->points()) {
      model::frame_jacobian(model, data, contact->frame(), p, J);
      residual -= J.topRows(3).transpose() * out.contact_forces.segment<3>(3 * point);
      normal += out.contact_forces[3 * point + 2];
      ++point;
    }
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8);
  // Nearly at rest, the feet carry the robot and the payload.
  EXPECT_NEAR(normal / ((model::total_mass(model) + 1.0) * 9.81), 1.0, 0.05);
}

TEST(Formulation, ContactsCanBeSwitchedOff) {
  const model::RobotModel model = model::RobotModel::load(model_path("icub_floating.xml"));
  WholeBodyController controller(model);
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  add_standard_tasks(model, controller, key);
  controller.add_sole_contacts();
  controller.set_contact_active("left_sole", false);
  const RobotState state{key, Eigen::VectorXd::Zero(model.nv())};
  const ControlOutput& out = controller.compute(state, 0.0);
  EXPECT_EQ(out.contact_forces.size(), 12);
  EXPECT_EQ(controller.last_problem().A_eq.rows(), 6);  // base rows; the right leg is substituted
  EXPECT_TRUE(out.tau.allFinite());
  controller.set_contact_active("left_sole", true);
  EXPECT_EQ(controller.compute(state, 0.01).contact_forces.size(), 24);
  EXPECT_THROW(controller.set_contact_active("nose", true), Error);
}

}  // namespace
}  // namespace wbtune::control
