// Task terms against finite differences of the model: along q(t) = q0 (+) (v t + a t^2 / 2),
// whose velocity is v and acceleration a at t = 0, the task coordinate's second derivative
// must equal A a + drift, i.e. A a - b when gains and reference accelerations are zero.
#include "test_helpers.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/control/com_task.hpp"
#include "wbtune/control/orientation_task.hpp"
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/posture_task.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace wbtune::control {
namespace {

using testing::displaced;
using testing::model_path;
using testing::random_vector;

struct Path {
  Eigen::VectorXd q0, v, a;
};

Path random_path(const model::RobotModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  Path p;
  const Eigen::VectorXd key = model.keyframe_qpos(model.floating_base() ? "stand" : "home");
  p.q0 = displaced(model, key, random_vector(rng, model.nv(), 0.2));
  p.v = random_vector(rng, model.nv(), 1.0);
  p.a = random_vector(rng, model.nv(), 3.0);
  return p;
}

void set_at(const model::RobotModel& model, model::RobotData& data, const Path& p, double t) {
  const Eigen::VectorXd q = displaced(model, p.q0, p.v * t + 0.5 * p.a * t * t);
  model::set_state(model, data, q, p.v + p.a * t);
  model::update(model, data);
}

class TaskDerivatives : public ::testing::TestWithParam<const char*> {};

TEST_P(TaskDerivatives, PositionTaskMatchesSecondDifference) {
  const model::RobotModel model = testing::load_robot(GetParam());
  model::RobotData data(model);
  PositionTask task(model, "hand", "r_hand", Eigen::Vector3d(0.05, 0.0, 0.0), "xyz", 0.0, 0.0);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Path p = random_path(model, seed);
    const double dt = 1e-4;
    set_at(model, data, p, -dt);
    task.update(model, data);
    const Eigen::Vector3d before = task.position();
    set_at(model, data, p, dt);
    task.update(model, data);
    const Eigen::Vector3d after = task.position();
    set_at(model, data, p, 0.0);
    task.update(model, data);
    const Eigen::Vector3d now = task.position();
    const Eigen::Vector3d fd_velocity = (after - before) / (2 * dt);
    const Eigen::Vector3d fd_acceleration = (after - 2 * now + before) / (dt * dt);
    EXPECT_LT((task.matrix() * p.v - fd_velocity).norm(), 1e-6 * (1 + fd_velocity.norm())) << "seed " << seed;
    // b = -drift with zero gains and zero reference.
    const Eigen::Vector3d predicted = task.matrix() * p.a - task.vector();
    EXPECT_LT((predicted - fd_acceleration).norm(), 1e-4 * (1 + fd_acceleration.norm())) << "seed " << seed;
    // Error = reference (zero) minus position; error rate = -velocity.
    EXPECT_LT((task.error() + now).norm(), 1e-12);
    EXPECT_LT((task.error_rate() + fd_velocity).norm(), 1e-6 * (1 + fd_velocity.norm()));
  }
}

TEST_P(TaskDerivatives, OrientationTaskMatchesSecondDifference) {
  const model::RobotModel model = testing::load_robot(GetParam());
  model::RobotData data(model);
  OrientationTask task(model, "hand_orientation", "r_hand", "xyz", 0.0, 0.0);
  for (unsigned seed = 4; seed <= 6; ++seed) {
    const Path p = random_path(model, seed);
    const double dt = 1e-4;
    set_at(model, data, p, -dt);
    task.update(model, data);
    const Eigen::Matrix3d before = task.rotation();
    set_at(model, data, p, dt);
    task.update(model, data);
    const Eigen::Matrix3d after = task.rotation();
    set_at(model, data, p, 0.0);
    task.update(model, data);
    const Eigen::Matrix3d now = task.rotation();
    // R(t) = exp(phi(t)) R(0) in world axes: omega = phi'(0), alpha = phi''(0).
    const Eigen::Vector3d phi_after = rotation_log(after * now.transpose());
    const Eigen::Vector3d phi_before = rotation_log(before * now.transpose());
    const Eigen::Vector3d fd_velocity = (phi_after - phi_before) / (2 * dt);
    const Eigen::Vector3d fd_acceleration = (phi_after + phi_before) / (dt * dt);
    EXPECT_LT((task.matrix() * p.v - fd_velocity).norm(), 1e-6 * (1 + fd_velocity.norm())) << "seed " << seed;
    EXPECT_LT((task.matrix() * p.a - task.vector() - fd_acceleration).norm(), 1e-4 * (1 + fd_acceleration.norm()))
        << "seed " << seed;
  }
}

TEST_P(TaskDerivatives, ComTaskMatchesSecondDifference) {
  const model::RobotModel model = testing::load_robot(GetParam());
  model::RobotData data(model);
  ComTask task(model, "xyz", 0.0, 0.0);
  for (unsigned seed = 7; seed <= 9; ++seed) {
    const Path p = random_path(model, seed);
    const double dt = 1e-4;
    set_at(model, data, p, -dt);
    task.update(model, data);
    const Eigen::Vector3d before = task.position();
    set_at(model, data, p, dt);
    task.update(model, data);
    const Eigen::Vector3d after = task.position();
    set_at(model, data, p, 0.0);
    task.update(model, data);
    const Eigen::Vector3d now = task.position();
    const Eigen::Vector3d fd_velocity = (after - before) / (2 * dt);
    const Eigen::Vector3d fd_acceleration = (after - 2 * now + before) / (dt * dt);
    EXPECT_LT((task.matrix() * p.v - fd_velocity).norm(), 1e-6 * (1 + fd_velocity.norm()));
    EXPECT_LT((task.matrix() * p.a - task.vector() - fd_acceleration).norm(), 1e-4 * (1 + fd_acceleration.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Icub, TaskDerivatives, ::testing::Values("icub_fixed.robot.yaml", "icub_floating.robot.yaml"));

TEST(Tasks, ControlLawCombinesReferenceGainsAndDrift) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  model::RobotData data(model);
  const Path p = random_path(model, 11);
  set_at(model, data, p, 0.0);
  PositionTask drift_only(model, "drift", "r_hand", Eigen::Vector3d(0.05, 0, 0), "xz", 0.0, 0.0);
  PositionTask task(model, "hand", "r_hand", Eigen::Vector3d(0.05, 0, 0), "xz", 20.0);
  EXPECT_DOUBLE_EQ(task.kd(), 2.0 * std::sqrt(20.0));
  drift_only.update(model, data);
  const Eigen::Vector3d p_ref(0.3, -0.1, 0.5), v_ref(0.1, 0.2, -0.3), a_ref(1.0, -2.0, 3.0);
  task.set_reference(p_ref, v_ref, a_ref);
  task.update(model, data);
  ASSERT_EQ(task.dimension(), 2);
  const Eigen::Vector3d position = task.position();
  const Eigen::Vector3d velocity = model::frame_velocity(model, data, task.frame(), task.offset()).head<3>();
  const int axes[2] = {0, 2};
  for (int r = 0; r < 2; ++r) {
    const int k = axes[r];
    const double expected = a_ref[k] + 20.0 * (p_ref[k] - position[k]) + task.kd() * (v_ref[k] - velocity[k]) +
                            drift_only.vector()[r];  // drift_only.b = -drift
    EXPECT_NEAR(task.vector()[r], expected, 1e-9);
    EXPECT_NEAR(task.error()[r], p_ref[k] - position[k], 1e-12);
  }
  task.set_axis_weight(2, 0.01);
  EXPECT_DOUBLE_EQ(task.weights()[1], 0.01);
  EXPECT_THROW(task.set_axis_weight(1, 1.0), Error);
  EXPECT_THROW(task.set_weight(-1.0), Error);
  EXPECT_THROW(PositionTask(model, "bad", "r_hand", Eigen::Vector3d::Zero(), "xw", 1.0), Error);
  EXPECT_THROW(PositionTask(model, "bad", "no_such_frame", Eigen::Vector3d::Zero(), "x", 1.0), Error);
}

// The generic accumulate() (rank-1 updates over the rows, skipping zero Jacobian columns)
// adds A' W A to the lower triangle only and leaves the strictly upper part as it was.
TEST(Tasks, AccumulateAddsTheWeightedGramMatrixToTheLowerTriangle) {
  for (const char* file : {"icub_fixed.robot.yaml", "icub_floating.robot.yaml"}) {
    SCOPED_TRACE(file);
    const model::RobotModel model = testing::load_robot(file);
    model::RobotData data(model);
    set_at(model, data, random_path(model, 21), 0.0);
    PositionTask hand(model, "hand", "r_hand", Eigen::Vector3d(0.05, 0.0, 0.0), "xyz", 10.0);
    ComTask com(model, "xy", 10.0);
    for (Task* task : std::initializer_list<Task*>{&hand, &com}) {
      task->update(model, data);
      Eigen::VectorXd weights = Eigen::VectorXd::LinSpaced(task->dimension(), 0.5, 3.0);
      weights[0] = 0.0;  // a zero-weight row contributes nothing
      task->set_weights(weights);
      std::mt19937 rng(3);
      const int nv = model.nv();
      const Eigen::MatrixXd H0 = Eigen::MatrixXd::NullaryExpr(nv, nv, [&] { return std::uniform_real_distribution<double>(-1, 1)(rng); });
      const Eigen::VectorXd g0 = random_vector(rng, nv, 1.0);
      Eigen::MatrixXd H = H0;
      Eigen::VectorXd g = g0;
      task->accumulate(H, g);
      const Eigen::MatrixXd& A = task->matrix();
      const Eigen::MatrixXd expected = H0 + A.transpose() * weights.asDiagonal() * A;
      const double scale = 1.0 + expected.cwiseAbs().maxCoeff();
      for (int col = 0; col < nv; ++col)
        for (int row = 0; row < nv; ++row) {
          if (row >= col) EXPECT_NEAR(H(row, col), expected(row, col), 1e-12 * scale) << row << ", " << col;
          else EXPECT_EQ(H(row, col), H0(row, col)) << "upper entry " << row << ", " << col << " was written";
        }
      EXPECT_LT((g - (g0 - A.transpose() * weights.asDiagonal() * task->vector())).norm(), 1e-12 * (1.0 + g.norm()));
    }
  }
}

TEST(Tasks, PostureTaskSelectsJointsAndExcludesTheBase) {
  const model::RobotModel model = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  model::RobotData data(model);
  const auto posture = make_full_posture_task(model, 5.0);
  EXPECT_EQ(posture->dimension(), model.nv() - 6);
  for (int dof : posture->dofs()) EXPECT_GE(dof, 6);
  const Path p = random_path(model, 12);
  set_at(model, data, p, 0.0);
  const Eigen::VectorXd key = model.keyframe_qpos("stand");
  posture->set_reference_from_qpos(key);
  posture->update(model, data);
  for (int r = 0; r < posture->dimension(); ++r) {
    const std::string& joint = posture->joint_names()[static_cast<std::size_t>(r)];
    const double e = key[model.joint_qpos(joint)] - p.q0[model.joint_qpos(joint)];
    const double de = -p.v[model.joint_dof(joint)];
    EXPECT_NEAR(posture->error()[r], e, 1e-12);
    EXPECT_NEAR(posture->vector()[r], 5.0 * e + posture->kd() * de, 1e-12);
  }
  // accumulate() (diagonal shortcut) equals the dense A' W A, -A' W b.
  Eigen::VectorXd weights = Eigen::VectorXd::LinSpaced(posture->dimension(), 0.1, 2.0);
  posture->set_weights(weights);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(model.nv(), model.nv());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(model.nv());
  posture->accumulate(H, g);
  const Eigen::MatrixXd& A = posture->matrix();
  EXPECT_LT((H - A.transpose() * weights.asDiagonal() * A).norm(), 1e-12);
  EXPECT_LT((g + A.transpose() * weights.asDiagonal() * posture->vector()).norm(), 1e-12);

  // Only the diagonal is touched, which is the lower-triangle contract of accumulate().
  EXPECT_TRUE(H.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().isZero(0.0));

  PostureTask torso(model, "torso_posture", {"torso_pitch", "torso_roll", "torso_yaw"}, 30.0);
  EXPECT_EQ(torso.dimension(), 3);
  EXPECT_THROW(PostureTask(model, "dup", {"torso_pitch", "torso_pitch"}, 1.0), Error);
  EXPECT_THROW(torso.set_reference(Eigen::VectorXd::Zero(2)), Error);
}

}  // namespace
}  // namespace wbtune::control
