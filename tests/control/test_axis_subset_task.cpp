// The axis subset shared by the position, orientation and CoM tasks (AxisSubsetTask): parsing
// and its error messages, per-axis weights on a subset, and the selected Jacobian rows against
// finite differences of the model.
#include "test_helpers.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/control/com_task.hpp"
#include "wbtune/control/orientation_task.hpp"
#include "wbtune/control/position_task.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace wbtune::control {
namespace {

using testing::displaced;
using testing::model_path;
using testing::random_vector;

// The message of the Error that `make` throws ("" when it throws none).
std::string error_message(const std::function<void()>& make) {
  try {
    make();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void expect_mentions(const std::string& message, const std::vector<std::string>& parts) {
  EXPECT_FALSE(message.empty()) << "no Error thrown";
  for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message << "\nlacks: " << part;
}

class AxisSubset : public ::testing::Test {
 protected:
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
};

TEST_F(AxisSubset, BadAxesNameTheTaskTheValueAndTheChoices) {
  const Eigen::Vector3d offset(0.05, 0.0, 0.0);
  expect_mentions(error_message([&] { PositionTask(model, "hand", "r_hand", offset, "xw", 1.0); }),
                  {"position task 'hand'", "'w'", "\"xw\"", "\"xyz\""});
  expect_mentions(error_message([&] { OrientationTask(model, "hand_orientation", "r_hand", "zxz", 1.0); }),
                  {"orientation task 'hand_orientation'", "'z' repeated", "\"zxz\"", "\"xyz\""});
  expect_mentions(error_message([&] { ComTask(model, "", 1.0); }), {"CoM task", "empty", "\"xyz\""});
  expect_mentions(error_message([&] { ComTask(model, "XY", 1.0); }), {"CoM task", "'X'", "\"XY\""});
}

TEST_F(AxisSubset, RowsFollowTheOrderOfTheAxesString) {
  const PositionTask xz(model, "xz", "r_hand", Eigen::Vector3d::Zero(), "xz", 1.0);
  const OrientationTask zx(model, "zx", "r_hand", "zx", 1.0);
  const ComTask y(model, "y", 1.0);
  EXPECT_EQ(xz.axes(), (std::vector<int>{0, 2}));
  EXPECT_EQ(zx.axes(), (std::vector<int>{2, 0}));
  EXPECT_EQ(y.axes(), (std::vector<int>{1}));
  EXPECT_EQ(xz.dimension(), 2);
  EXPECT_EQ(zx.dimension(), 2);
  EXPECT_EQ(y.dimension(), 1);
}

TEST_F(AxisSubset, AxisWeightSetsTheRowOfThatAxisOnly) {
  OrientationTask task(model, "hand_orientation", "r_hand", "zx", 1.0);
  task.set_weight(0.5);
  task.set_axis_weight(0, 2.0);  // x is the second row
  EXPECT_EQ(task.weights(), Eigen::Vector2d(0.5, 2.0));
  task.set_axis_weight(2, 3.0);
  EXPECT_EQ(task.weights(), Eigen::Vector2d(3.0, 2.0));
  expect_mentions(error_message([&] { task.set_axis_weight(1, 1.0); }),
                  {"orientation task 'hand_orientation'", "axis 1 (y)", "\"zx\""});
  EXPECT_THROW(task.set_axis_weight(0, -1.0), Error);
  EXPECT_EQ(task.weights(), Eigen::Vector2d(3.0, 2.0));  // unchanged by the rejected weights

  ComTask com(model, "xy", 1.0);
  com.set_axis_weight(1, 0.25);
  EXPECT_EQ(com.weights(), Eigen::Vector2d(1.0, 0.25));
  expect_mentions(error_message([&] { com.set_axis_weight(2, 1.0); }), {"CoM task", "axis 2 (z)", "\"xy\""});
}

TEST_F(AxisSubset, RejectedReferenceKeepsThePreviousOne) {
  PositionTask task(model, "hand", "r_hand", Eigen::Vector3d::Zero(), "xz", 1.0);
  task.set_reference(Eigen::Vector3d(0.1, 0.2, 0.3));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_mentions(error_message([&] { task.set_reference(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, nan, 0)); }),
                  {"position task 'hand'", "reference must be finite"});
  EXPECT_EQ(task.reference_position(), Eigen::Vector3d(0.1, 0.2, 0.3));
  ComTask com(model, "xy", 1.0);
  expect_mentions(error_message([&] { com.set_reference(Eigen::Vector3d(nan, 0, 0)); }), {"CoM task", "finite"});
  OrientationTask orientation(model, "o", "r_hand", "xyz", 1.0);
  expect_mentions(error_message([&] { orientation.set_reference(Eigen::Matrix3d::Constant(nan)); }),
                  {"orientation task 'o'", "finite"});
}

// The "xz" rows of a position task, against central differences of the point's world
// position along q(t) = q0 (+) v t (velocity rows) and q0 (+) (v t + a t^2 / 2) (drift).
class AxisSubsetJacobian : public ::testing::TestWithParam<const char*> {};

TEST_P(AxisSubsetJacobian, XzPositionRowsMatchFiniteDifferences) {
  const model::RobotModel model = testing::load_robot(GetParam());
  model::RobotData data(model);
  const Eigen::Vector3d offset(0.05, 0.0, 0.0);
  PositionTask task(model, "hand", "r_hand", offset, "xz", 0.0, 0.0);
  const model::Frame frame = model.frame("r_hand");
  std::mt19937 rng(5);
  const Eigen::VectorXd key = model.keyframe_qpos(model.floating_base() ? "stand" : "home");
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q0 = displaced(model, key, random_vector(rng, model.nv(), 0.2));
    const Eigen::VectorXd v = random_vector(rng, model.nv(), 1.0), a = random_vector(rng, model.nv(), 3.0);
    const auto position_at = [&](double t) {
      model::set_state(model, data, displaced(model, q0, v * t + 0.5 * a * t * t), v + a * t);
      model::update(model, data);
      return model::point_position(model, data, frame, offset);
    };
    const double dt = 1e-4;
    const Eigen::Vector3d before = position_at(-dt), after = position_at(dt), now = position_at(0.0);
    task.update(model, data);
    ASSERT_EQ(task.matrix().rows(), 2);
    const Eigen::Vector3d fd_velocity = (after - before) / (2 * dt);
    const Eigen::Vector3d fd_acceleration = (after - 2 * now + before) / (dt * dt);
    const Eigen::VectorXd velocity = task.matrix() * v, acceleration = task.matrix() * a - task.vector();
    for (int row = 0; row < 2; ++row) {
      const int axis = task.axes()[static_cast<std::size_t>(row)];
      EXPECT_NEAR(velocity[row], fd_velocity[axis], 1e-6 * (1 + fd_velocity.norm())) << "trial " << trial;
      EXPECT_NEAR(acceleration[row], fd_acceleration[axis], 1e-4 * (1 + fd_acceleration.norm())) << "trial " << trial;
      EXPECT_EQ(task.error()[row], -now[axis]);  // zero reference
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Icub, AxisSubsetJacobian, ::testing::Values("icub_fixed.robot.yaml", "icub_floating.robot.yaml"));

}  // namespace
}  // namespace wbtune::control
