// The QP solution must satisfy the physics it was built from, checked with quantities
// computed independently of the formulation (point Jacobians from the model layer):
//   M qdd + h - passive = S tau + sum_points J_p' f_p   (all nv rows)
//   sole frame acceleration J qdd + drift = 0, friction cones, torque limits.
#include "test_helpers.hpp"
#include "wbtune/control/com_task.hpp"
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/posture_task.hpp"
#include "wbtune/control/whole_body_controller.hpp"

#include "qp_test_support.hpp"
#include "wbtune/qp/active_set_solver.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace wbtune::control {
namespace {

using testing::data_path;
using testing::displaced;
using testing::model_path;
using testing::random_vector;

void add_standard_tasks(const model::RobotModel& model, WholeBodyController& controller, const Eigen::VectorXd& key,
                        double hand_weight = 0.05) {
  auto& posture = controller.add_task(make_full_posture_task(model, 5.0));
  posture.set_weight(1e-4);
  posture.set_reference_from_qpos(key);
  auto& hand = controller.add_task(
      std::make_unique<PositionTask>(model, "hand", "r_hand", Eigen::Vector3d(0.05, 0, 0), "xyz", 70.0));
  hand.set_weight(hand_weight);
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
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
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
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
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
    // Same strictly convex problem in other coordinates: same optimum.
    EXPECT_LT((a.qdd - b.qdd).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + b.qdd.cwiseAbs().maxCoeff()));
    EXPECT_LT((a.tau - b.tau).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + b.tau.cwiseAbs().maxCoeff()));
  }
}

// Along a smooth sequence of states (one control step apart) the solver mostly reuses the
// previous active set directly, falls back to the dual method when the set changes, and the
// commands equal those of a controller whose solver always starts cold.
TEST(Formulation, DirectWarmStartGivesTheColdSolversCommands) {
  for (const char* file : {"icub_floating.robot.yaml", "icub_fixed.robot.yaml"}) {
    SCOPED_TRACE(file);
    const model::RobotModel model = testing::load_robot(file);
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
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_fixed.robot.yaml"));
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
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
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
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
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

// Dynamics of all nv rows, sole accelerations and friction cones of a controller's output,
// checked with the model layer alone (not the formulation).
void expect_physical(const model::RobotModel& model, WholeBodyController& controller, const RobotState& state,
                     const ControlOutput& out) {
  model::RobotData data(model);
  model::set_state(model, data, state.qpos, state.qvel);
  model::update(model, data);
  Eigen::VectorXd residual =
      data.mass_matrix * out.qdd + data.bias_forces - data.passive_forces - model.actuation_selection() * out.tau;
  int point = 0;
  model::Matrix6X J(6, model.nv());
  for (const auto& contact : controller.contacts()) {
    if (!contact->active()) continue;
    model::frame_jacobian(model, data, contact->frame(), Eigen::Vector3d::Zero(), J);
    EXPECT_LT((J * out.qdd + model::frame_drift(model, data, contact->frame())).norm(), 1e-8) << contact->name();
    const Eigen::Vector3d normal = model::frame_pose(model, data, contact->frame()).rotation.col(2);
    for (const Eigen::Vector3d& offset : contact->points()) {
      model::frame_jacobian(model, data, contact->frame(), offset, J);
      const Eigen::Vector3d f = out.contact_forces.segment<3>(3 * point++);
      residual -= J.topRows(3).transpose() * f;
      EXPECT_GE(f.dot(normal), -1e-8);
      EXPECT_LE((f - f.dot(normal) * normal).norm(), f.dot(normal) + 1e-8);
    }
  }
  EXPECT_EQ(out.contact_forces.size(), 3 * point);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8) << residual.transpose();
}

// The last QP solved again by a cold solver: KKT conditions from the data alone, and the same
// point as ALGLIB's interior-point method.
void expect_kkt_and_reference(const qp::QpProblem& problem) {
  qp::ActiveSetSolver solver;
  const qp::QpResult result = solver.solve(problem);
  ASSERT_EQ(result.status, qp::QpStatus::Optimal) << result.message;
  EXPECT_LT(qp::test::kkt_residuals(problem, result).worst(), 1e-8);
  const std::optional<Eigen::VectorXd> reference = qp::test::alglib_solution(problem);
  ASSERT_TRUE(reference.has_value());
  EXPECT_LT(qp::test::relative_difference(result.x, *reference), 1e-5);
}

// legs_5_7.xml: the left leg has 5 joints (its sole rows stay equalities), the right one 7
// (6 of them are eliminated, the best conditioned block). The reduced QP must be the explicit
// QP in other coordinates: same accelerations and torques.
TEST(Formulation, LegsOfFiveAndSevenJointsGiveTheExplicitOptimum) {
  const model::RobotModel model = model::RobotModel::load_description(data_path("legs_5_7.robot.yaml"));
  ASSERT_EQ(model.nv(), 22);
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  ControllerSettings explicit_settings;
  explicit_settings.reduce_contact_chains = false;
  WholeBodyController reduced(model), full(model, explicit_settings);
  for (WholeBodyController* c : {&reduced, &full}) {
    add_standard_tasks(model, *c, key, 1.0);
    c->add_sole_contacts();
  }
  const std::vector<ContactChain> chains = reduced.contact_chains();
  ASSERT_EQ(chains.size(), 2u);
  EXPECT_FALSE(chains[0].eliminated);
  EXPECT_NE(chains[0].reason.find("5 actuated joints"), std::string::npos) << chains[0].reason;
  EXPECT_TRUE(chains[1].eliminated);
  EXPECT_EQ(chains[1].chain.size(), 7u);
  EXPECT_TRUE(chains[1].eliminated_joints.empty());  // chosen at the first step's state
  std::mt19937 rng(17);
  double largest_difference = 0.0;
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE(trial);
    RobotState state{displaced(model, key, random_vector(rng, model.nv(), 0.05)), random_vector(rng, model.nv(), 0.3)};
    const ControlOutput& a = reduced.compute(state, 0.0);
    ASSERT_EQ(a.mode, ControlMode::Optimal) << a.message;
    ASSERT_EQ(a.formulation, Variant::Reduced);
    // base rows + the left sole's rows; the right leg's 6 accelerations are substituted.
    EXPECT_EQ(reduced.last_problem().A_eq.rows(), 6 + 6);
    EXPECT_EQ(reduced.last_problem().variables(), model.nv() - 6 + 3 * 8);
    expect_physical(model, reduced, state, a);
    expect_kkt_and_reference(reduced.last_problem());
    const Eigen::VectorXd qdd = a.qdd, tau = a.tau;
    const ControlOutput& b = full.compute(state, 0.0);
    ASSERT_EQ(b.mode, ControlMode::Optimal) << b.message;
    EXPECT_EQ(full.last_problem().A_eq.rows(), 6 + 12);
    expect_physical(model, full, state, b);
    expect_kkt_and_reference(full.last_problem());
    largest_difference = std::max({largest_difference, qp::test::relative_difference(qdd, b.qdd),
                                   qp::test::relative_difference(tau, b.tau)});
  }
  EXPECT_LT(largest_difference, 1e-9);
  const std::string summary = reduced.formulation_summary();
  EXPECT_NE(summary.find("left_sole: general path"), std::string::npos) << summary;
  EXPECT_NE(summary.find("right_sole: eliminated, 6 of its 7 chain joints"), std::string::npos) << summary;
}

// Of the 7 right-leg joints, the 6 whose block of the sole Jacobian is best conditioned at
// the state are the eliminated ones (checked against all 7 subsets).
TEST(Formulation, SevenJointLegEliminatesItsBestConditionedBlock) {
  const model::RobotModel model = model::RobotModel::load_description(data_path("legs_5_7.robot.yaml"));
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  WholeBodyController controller(model);
  add_standard_tasks(model, controller, key, 1.0);
  controller.add_sole_contacts();
  std::mt19937 rng(3);
  const RobotState state{displaced(model, key, random_vector(rng, model.nv(), 0.1)), Eigen::VectorXd::Zero(model.nv())};
  ASSERT_EQ(controller.compute(state, 0.0).mode, ControlMode::Optimal);
  const ContactChain right = controller.contact_chains()[1];
  ASSERT_EQ(right.eliminated_joints.size(), 6u);
  const model::Matrix6X& J = controller.contacts()[1]->frame_jacobian();
  const auto rcond = [&](const std::vector<std::string>& joints) {
    Eigen::Matrix<double, 6, 6> block;
    for (int k = 0; k < 6; ++k) block.col(k) = J.col(model.joint_dof(joints[static_cast<std::size_t>(k)]));
    return Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>>(block).rcond();
  };
  double best = 0.0;
  for (std::size_t left_out = 0; left_out < right.chain.size(); ++left_out) {
    std::vector<std::string> joints = right.chain;
    joints.erase(joints.begin() + static_cast<std::ptrdiff_t>(left_out));
    best = std::max(best, rcond(joints));
  }
  EXPECT_GT(best, 1e-6);
  EXPECT_DOUBLE_EQ(rcond(right.eliminated_joints), best);
}

// With the hip rolled by 90 degrees the hip pitch axis lines up with the hip yaw axis: the
// block chosen at the stand pose (which has both) is near singular there, and the controller
// chooses another one without both (dropping its warm start); back at the stand pose that one
// has lost its conditioning in turn and the stand pose's best block is chosen again. Every
// step is the explicit optimum.
TEST(Formulation, SevenJointLegChoosesAgainWhenItsBlockDegrades) {
  const model::RobotModel model = model::RobotModel::load_description(data_path("legs_5_7.robot.yaml"));
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  ControllerSettings explicit_settings;
  explicit_settings.reduce_contact_chains = false;
  WholeBodyController reduced(model), full(model, explicit_settings);
  for (WholeBodyController* c : {&reduced, &full}) {
    add_standard_tasks(model, *c, key, 1.0);
    c->add_sole_contacts();
  }
  Eigen::VectorXd rolled = key;
  rolled[model.joint_qpos("r_hip_roll")] = 1.56;
  std::vector<std::vector<std::string>> chosen;
  const std::array<const Eigen::VectorXd*, 3> poses{&key, &rolled, &key};
  for (const Eigen::VectorXd* qpos : poses) {
    SCOPED_TRACE(chosen.size());
    const RobotState state{*qpos, Eigen::VectorXd::Zero(model.nv())};
    const ControlOutput& a = reduced.compute(state, 0.0);
    ASSERT_EQ(a.mode, ControlMode::Optimal) << a.message;
    ASSERT_EQ(a.formulation, Variant::Reduced);
    const Eigen::VectorXd tau = a.tau, qdd = a.qdd;
    chosen.push_back(reduced.contact_chains()[1].eliminated_joints);
    const ControlOutput& b = full.compute(state, 0.0);
    ASSERT_EQ(b.mode, ControlMode::Optimal) << b.message;
    EXPECT_LT(qp::test::relative_difference(tau, b.tau), 1e-9);
    EXPECT_LT(qp::test::relative_difference(qdd, b.qdd), 1e-9);
    expect_kkt_and_reference(reduced.last_problem());
  }
  const auto has = [](const std::vector<std::string>& joints, const char* joint) {
    return std::find(joints.begin(), joints.end(), joint) != joints.end();
  };
  EXPECT_TRUE(has(chosen[0], "r_hip_yaw") && has(chosen[0], "r_hip_pitch"));
  EXPECT_FALSE(has(chosen[1], "r_hip_yaw") && has(chosen[1], "r_hip_pitch"));
  EXPECT_EQ(chosen[2], chosen[0]);
}

// Sole polygons of any count and shape: a triangle and a hexagon carry the robot.
TEST(Formulation, ContactPolygonsOfThreeAndSixPoints) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  WholeBodyController controller(model);
  add_standard_tasks(model, controller, key);
  controller.add_contact("left_sole", model.description().left_sole_frame,
                         {{-0.02, 0.02, 0.0}, {-0.02, -0.02, 0.0}, {0.06, 0.0, 0.0}});
  std::vector<Eigen::Vector3d> hexagon;
  for (int k = 0; k < 6; ++k)
    hexagon.emplace_back(0.02 + 0.04 * std::cos(k * std::numbers::pi / 3.0), 0.02 * std::sin(k * std::numbers::pi / 3.0), 0.0);
  controller.add_contact("right_sole", model.description().right_sole_frame, hexagon);
  std::mt19937 rng(4);
  const RobotState state{displaced(model, key, random_vector(rng, model.nv(), 0.02)), random_vector(rng, model.nv(), 0.1)};
  const ControlOutput& out = controller.compute(state, 0.0);
  ASSERT_EQ(out.mode, ControlMode::Optimal) << out.message;
  EXPECT_EQ(out.contact_forces.size(), 3 * (3 + 6));
  expect_physical(model, controller, state, out);
  expect_kkt_and_reference(controller.last_problem());
}

}  // namespace
}  // namespace wbtune::control
