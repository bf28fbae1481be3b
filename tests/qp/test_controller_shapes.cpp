// The controller QP shapes of qp/random_qp.hpp, which `bench qp` and the QP tests draw random
// problems of, are the shapes the whole-body controller builds today: for each shape, the
// controller its scenario sets up (robot, soles, torque limits) is built at the robot's
// initial state and the dimensions of its QP are compared with the shape's spec. A change to
// the formulation that changes a shape fails here, naming the shape and the dimension.
#include "wbtune/common/error.hpp"
#include "wbtune/control/posture_task.hpp"
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/qp/random_qp.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace wbtune::qp {
namespace {

struct Dimensions {
  int variables = 0, equalities = 0, rows = 0, two_sided_rows = 0, bounded_variables = 0;
};

Dimensions dimensions_of(const QpProblem& p) {
  Dimensions d;
  d.variables = p.variables();
  d.equalities = static_cast<int>(p.A_eq.rows());
  d.rows = static_cast<int>(p.C.rows());
  for (Eigen::Index i = 0; i < p.C.rows(); ++i)
    d.two_sided_rows += std::isfinite(p.c_lower[i]) && std::isfinite(p.c_upper[i]);
  for (Eigen::Index i = 0; i < p.x_lower.size(); ++i)
    d.bounded_variables += std::isfinite(p.x_lower[i]) || std::isfinite(p.x_upper[i]);
  return d;
}

// The first QP of the controller that `scenario_file` sets up, at its robot's initial state.
Dimensions controller_qp_of(const std::string& scenario_file, bool reduced) {
  const scenario::Scenario s = scenario::load_scenario(std::string(WBTUNE_SOURCE_DIR) + "/" + scenario_file);
  const model::RobotModel robot = s.described_robot ? model::RobotModel::load_description(*s.described_robot)
                                                    : model::RobotModel::load_description(s.robot_description);
  control::ControllerSettings settings;
  settings.reduce_contact_chains = reduced;
  control::WholeBodyController controller(robot, settings);
  if (s.torque_limit) {
    const Eigen::VectorXd limit = Eigen::VectorXd::Constant(robot.nu(), *s.torque_limit);
    controller.set_torque_limits((-limit).cwiseMax(robot.torque_lower()), limit.cwiseMin(robot.torque_upper()));
  }
  const Eigen::VectorXd qpos = robot.initial_qpos();
  auto& posture = controller.add_task(control::make_full_posture_task(robot, 5.0));
  posture.set_reference_from_qpos(qpos);
  if (s.contacts) {
    control::ContactParameters contact;
    contact.friction = s.friction;
    controller.add_sole_contacts(contact);
  }
  const control::ControlOutput& out = controller.compute({qpos, Eigen::VectorXd::Zero(robot.nv())}, 0.0);
  EXPECT_EQ(out.mode, control::ControlMode::Optimal) << out.message;
  EXPECT_EQ(out.formulation, reduced ? control::Variant::Reduced : control::Variant::Explicit);
  return dimensions_of(controller.last_problem());
}

TEST(ControllerQpShapes, EachShapeIsTheQpItsScenarioBuilds) {
  ASSERT_FALSE(controller_qp_shapes().empty());
  for (const ControllerQpShape& shape : controller_qp_shapes()) {
    SCOPED_TRACE(shape.key + ": " + shape.description);
    const Dimensions built = controller_qp_of(shape.scenario, shape.reduced);
    const RandomQpSpec& spec = shape.spec;
    EXPECT_EQ(spec.variables, built.variables);
    EXPECT_EQ(spec.equalities, built.equalities);
    EXPECT_EQ(spec.inequality_rows, built.rows);
    EXPECT_EQ(spec.bounded_variables, built.bounded_variables);
    // The spec draws each row two-sided with this probability: on average the controller's count.
    EXPECT_EQ(std::lround(spec.two_sided_fraction * spec.inequality_rows), built.two_sided_rows);
    // The measured active count must be one the generator can build around.
    EXPECT_LE(spec.equalities + spec.active, spec.variables);
    EXPECT_LE(spec.active, spec.inequality_rows + spec.bounded_variables);
  }
}

TEST(ControllerQpShapes, KeysAreUniqueAndTheDefaultIsTheFloatingIcub) {
  std::set<std::string> keys;
  for (const ControllerQpShape& shape : controller_qp_shapes()) EXPECT_TRUE(keys.insert(shape.key).second) << shape.key;
  const ControllerQpShape& floating = controller_qp_shape("floating_icub");
  EXPECT_EQ(floating.spec.variables, controller_sized_spec().variables);
  EXPECT_EQ(floating.spec.equalities, controller_sized_spec().equalities);
  EXPECT_EQ(floating.spec.inequality_rows, controller_sized_spec().inequality_rows);
  EXPECT_THROW(controller_qp_shape("no_such_shape"), Error);
}

}  // namespace
}  // namespace wbtune::qp
