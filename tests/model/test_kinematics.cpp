// Frame and centre-of-mass kinematics against central finite differences at random states,
// on the test models and (when present) the project's iCub models.
#include "model_test_support.hpp"

#include "wbtune/model/kinematics.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace wbtune::model::test {
namespace {

struct ModelCase {
  std::string label;
  std::string path;
  bool expect_floating;
};

std::ostream& operator<<(std::ostream& os, const ModelCase& c) { return os << c.label; }

class Kinematics : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override {
    model_ = std::make_unique<RobotModel>(load_model_or_description(GetParam().path));
    ASSERT_EQ(model_->floating_base(), GetParam().expect_floating);
    frames_ = all_frames(*model_);
  }
  static constexpr int kStates = 3;
  static constexpr double kStep = 1e-6;
  static constexpr double kTolerance = 1e-5;
  const std::vector<Eigen::Vector3d> offsets_{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.05, -0.03, 0.02)};
  std::unique_ptr<RobotModel> model_;
  std::vector<Frame> frames_;
};

TEST_P(Kinematics, FrameJacobianMatchesFiniteDifferences) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937 rng(7);
  const int nv = model.nv();
  for (int s = 0; s < kStates; ++s) {
    Eigen::VectorXd qpos, qvel;
    random_state(model, rng, qpos, qvel);
    set_and_update(model, data, qpos, qvel);
    std::vector<Matrix6X> analytic;
    for (const Frame& f : frames_)
      for (const Eigen::Vector3d& offset : offsets_) {
        Matrix6X jac;
        frame_jacobian(model, data, f, offset, jac);
        analytic.push_back(jac);
      }
    std::vector<Matrix6X> numeric(analytic.size(), Matrix6X::Zero(6, nv));
    for (int k = 0; k < nv; ++k) {
      const Eigen::VectorXd direction = Eigen::VectorXd::Unit(nv, k);
      std::vector<Pose> plus, minus;
      std::vector<Eigen::Vector3d> plus_points, minus_points;
      for (int sign : {+1, -1}) {
        set_and_update(model, data, integrate(model, qpos, direction, sign * kStep), qvel);
        for (const Frame& f : frames_)
          for (const Eigen::Vector3d& offset : offsets_) {
            (sign > 0 ? plus : minus).push_back(frame_pose(model, data, f));
            (sign > 0 ? plus_points : minus_points).push_back(point_position(model, data, f, offset));
          }
      }
      for (std::size_t i = 0; i < analytic.size(); ++i) {
        numeric[i].col(k).head<3>() = (plus_points[i] - minus_points[i]) / (2 * kStep);
        numeric[i].col(k).tail<3>() = rotation_difference(plus[i].rotation, minus[i].rotation) / (2 * kStep);
      }
    }
    for (std::size_t i = 0; i < analytic.size(); ++i)
      EXPECT_LT(relative_error(analytic[i], numeric[i]), kTolerance)
          << "frame " << frames_[i / offsets_.size()].name << " offset " << offsets_[i % offsets_.size()].transpose()
          << "\nanalytic\n" << analytic[i] << "\nnumeric\n" << numeric[i];
  }
}

TEST_P(Kinematics, FrameJacobianEqualsMujocoJac) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937 rng(11);
  Eigen::VectorXd qpos, qvel;
  random_state(model, rng, qpos, qvel);
  set_and_update(model, data, qpos, qvel);
  const int nv = model.nv();
  using RowMajor3X = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  for (const Frame& f : frames_)
    for (const Eigen::Vector3d& offset : offsets_) {
      Matrix6X jac;
      frame_jacobian(model, data, f, offset, jac);
      RowMajor3X jacp(3, nv), jacr(3, nv);
      const Eigen::Vector3d p = point_position(model, data, f, offset);
      mj_jac(model.mj(), data.mj(), jacp.data(), jacr.data(), p.data(), f.body_id);
      EXPECT_LT((jac.topRows<3>() - jacp).norm(), 1e-12) << f.name;
      EXPECT_LT((jac.bottomRows<3>() - jacr).norm(), 1e-12) << f.name;
    }
}

TEST_P(Kinematics, FrameVelocityEqualsJacobianTimesQdotAndMujoco) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937 rng(13);
  for (int s = 0; s < kStates; ++s) {
    Eigen::VectorXd qpos, qvel;
    random_state(model, rng, qpos, qvel);
    set_and_update(model, data, qpos, qvel);
    for (const Frame& f : frames_) {
      for (const Eigen::Vector3d& offset : offsets_) {
        Matrix6X jac;
        frame_jacobian(model, data, f, offset, jac);
        const Vector6 expected = jac * qvel;
        EXPECT_LT(relative_error(frame_velocity(model, data, f, offset), expected), 1e-12) << f.name;
      }
      // MuJoCo's own object velocity ([angular; linear] at the frame origin, world axes).
      Vector6 mujoco;
      mj_objectVelocity(model.mj(), data.mj(), f.kind == FrameKind::Body ? mjOBJ_XBODY : mjOBJ_SITE, f.id,
                        mujoco.data(), 0);
      const Vector6 ours = frame_velocity(model, data, f);
      EXPECT_LT((ours.head<3>() - mujoco.tail<3>()).norm(), 1e-10) << f.name;
      EXPECT_LT((ours.tail<3>() - mujoco.head<3>()).norm(), 1e-10) << f.name;
    }
  }
}

TEST_P(Kinematics, FrameDriftMatchesFiniteDifferences) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937 rng(17);
  for (int s = 0; s < kStates; ++s) {
    Eigen::VectorXd qpos, qvel;
    random_state(model, rng, qpos, qvel);
    set_and_update(model, data, qpos, qvel);
    std::vector<Vector6> analytic;
    for (const Frame& f : frames_)
      for (const Eigen::Vector3d& offset : offsets_) analytic.push_back(frame_drift(model, data, f, offset));
    // Along the path q(t) with constant qvel (qddot = 0), d/dt (J(q) qdot) = Jdot qdot.
    std::vector<Vector6> plus, minus;
    for (int sign : {+1, -1}) {
      set_and_update(model, data, integrate(model, qpos, qvel, sign * kStep), qvel);
      for (const Frame& f : frames_)
        for (const Eigen::Vector3d& offset : offsets_)
          (sign > 0 ? plus : minus).push_back(frame_velocity(model, data, f, offset));
    }
    for (std::size_t i = 0; i < analytic.size(); ++i) {
      const Vector6 numeric = (plus[i] - minus[i]) / (2 * kStep);
      EXPECT_LT(relative_error(analytic[i], numeric), kTolerance)
          << "frame " << frames_[i / offsets_.size()].name << " offset " << offsets_[i % offsets_.size()].transpose()
          << "\nanalytic " << analytic[i].transpose() << "\nnumeric  " << numeric.transpose();
    }
  }
}

TEST_P(Kinematics, ComJacobianAndDriftMatchFiniteDifferences) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937 rng(19);
  const int nv = model.nv();
  for (int s = 0; s < kStates; ++s) {
    Eigen::VectorXd qpos, qvel;
    random_state(model, rng, qpos, qvel);
    set_and_update(model, data, qpos, qvel);
    Matrix3X jac;
    com_jacobian(model, data, jac);
    const Eigen::Vector3d drift = com_drift(model, data);
    EXPECT_LT(relative_error(com_velocity(model, data), Eigen::Vector3d(jac * qvel)), 1e-12);

    Matrix3X numeric(3, nv);
    for (int k = 0; k < nv; ++k) {
      const Eigen::VectorXd direction = Eigen::VectorXd::Unit(nv, k);
      set_and_update(model, data, integrate(model, qpos, direction, kStep), qvel);
      const Eigen::Vector3d plus = com_position(model, data);
      set_and_update(model, data, integrate(model, qpos, direction, -kStep), qvel);
      numeric.col(k) = (plus - com_position(model, data)) / (2 * kStep);
    }
    EXPECT_LT(relative_error(jac, numeric), kTolerance) << "analytic\n" << jac << "\nnumeric\n" << numeric;

    set_and_update(model, data, integrate(model, qpos, qvel, kStep), qvel);
    const Eigen::Vector3d plus = com_velocity(model, data);
    set_and_update(model, data, integrate(model, qpos, qvel, -kStep), qvel);
    const Eigen::Vector3d numeric_drift = (plus - com_velocity(model, data)) / (2 * kStep);
    EXPECT_LT(relative_error(drift, numeric_drift), kTolerance)
        << "analytic " << drift.transpose() << "\nnumeric  " << numeric_drift.transpose();
  }
}

TEST_P(Kinematics, ComIsTheMassWeightedMeanOfBodyCentres) {
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937 rng(23);
  Eigen::VectorXd qpos, qvel;
  random_state(model, rng, qpos, qvel);
  set_and_update(model, data, qpos, qvel);
  const mjModel* m = model.mj();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b) {
    sum += m->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(data.mj()->xipos + 3 * b);
    mass += m->body_mass[b];
  }
  EXPECT_NEAR(total_mass(model), mass, 1e-12 * mass);
  EXPECT_LT((com_position(model, data) - sum / mass).norm(), 1e-12);
}

// The test models, then every shipped robot model (floating when it declares a free joint) and
// description (its base as its model file has it).
std::vector<ModelCase> model_cases() {
  std::vector<ModelCase> cases{{"arm7", data_file("arm7.xml"), false},
                               {"floating_chain", data_file("floating_chain.xml"), true},
                               {"tiny_urdf", data_file("tiny.urdf"), false}};
  for (const std::string& file : shipped_robot_models()) {
    std::string model_file = file;
    if (file.ends_with(".robot.yaml"))
      model_file = (std::filesystem::path(file).parent_path() / YAML::LoadFile(file)["model"].as<std::string>()).string();
    cases.push_back({"shipped_" + wbtune::test::shipped_label(file), file, declared_free_joints(model_file) == 1});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Models, Kinematics, ::testing::ValuesIn(model_cases()),
                         [](const ::testing::TestParamInfo<ModelCase>& info) { return info.param.label; });

}  // namespace
}  // namespace wbtune::model::test
