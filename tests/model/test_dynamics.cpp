// Joint-space dynamics: M qdd + h - passive against MuJoCo's inverse dynamics, gravity forces
// against the CoM Jacobian, passive forces against hand-computed springs and dampers.
#include "model_test_support.hpp"

#include "wbtune/model/dynamics.hpp"
#include "wbtune/model/kinematics.hpp"

#include <gtest/gtest.h>

namespace wbtune::model::test {
namespace {

class Dynamics : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    model_ = std::make_unique<RobotModel>(load_model_or_description(GetParam()));
  }
  std::unique_ptr<RobotModel> model_;
};

TEST_P(Dynamics, InverseDynamicsEqualsMujocoInverse) {
  const RobotModel& model = *model_;
  RobotData data(model);
  // Reference: mj_inverse on a copy whose constraint solver is off (no contacts, no limits),
  // which is exactly the unconstrained rigid-body dynamics the controller works with.
  mjModel* reference_model = mj_copyModel(nullptr, model.mj());
  reference_model->opt.disableflags |= mjDSBL_CONSTRAINT;
  mjData* reference = mj_makeData(reference_model);
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(-3.0, 3.0);
  for (int s = 0; s < 4; ++s) {
    Eigen::VectorXd qpos, qvel;
    random_state(model, rng, qpos, qvel);
    Eigen::VectorXd qacc(model.nv());
    for (int k = 0; k < model.nv(); ++k) qacc[k] = unit(rng);
    set_and_update(model, data, qpos, qvel);
    Eigen::VectorXd ours;
    inverse_dynamics(model, data, qacc, ours);

    Eigen::Map<Eigen::VectorXd>(reference->qpos, model.nq()) = qpos;
    Eigen::Map<Eigen::VectorXd>(reference->qvel, model.nv()) = qvel;
    Eigen::Map<Eigen::VectorXd>(reference->qacc, model.nv()) = qacc;
    mj_inverse(reference_model, reference);
    const Eigen::Map<const Eigen::VectorXd> expected(reference->qfrc_inverse, model.nv());
    EXPECT_LT(relative_error(ours, expected), 1e-10) << "ours " << ours.transpose() << "\nmujoco " << expected.transpose();

    // The dense M is symmetric positive definite and acts like MuJoCo's sparse one.
    EXPECT_LT((data.mass_matrix - data.mass_matrix.transpose()).norm(), 1e-14 * data.mass_matrix.norm());
    EXPECT_EQ(data.mass_matrix.llt().info(), Eigen::Success);
    Eigen::VectorXd mujoco_product(model.nv());
    mj_mulM(model.mj(), data.mj(), mujoco_product.data(), qacc.data());
    EXPECT_LT(relative_error(Eigen::VectorXd(data.mass_matrix * qacc), mujoco_product), 1e-12);
    EXPECT_LT(relative_error(nonlinear_forces(data), Eigen::VectorXd(data.bias_forces - data.passive_forces)), 1e-15);
  }
  mj_deleteData(reference);
  mj_deleteModel(reference_model);
}

TEST_P(Dynamics, GravityForcesAreMinusComJacobianTransposeTimesWeight) {
  // At rest h(q, 0) = g(q) = -J_com^T m_total gravity (potential energy m g . com).
  const RobotModel& model = *model_;
  RobotData data(model);
  std::mt19937 rng(31);
  Eigen::VectorXd qpos, qvel;
  random_state(model, rng, qpos, qvel);
  set_and_update(model, data, qpos, Eigen::VectorXd::Zero(model.nv()));
  Matrix3X jac;
  com_jacobian(model, data, jac);
  const Eigen::Map<const Eigen::Vector3d> gravity(model.mj()->opt.gravity);
  const Eigen::VectorXd expected = -jac.transpose() * (total_mass(model) * gravity);
  EXPECT_LT(relative_error(data.bias_forces, expected), 1e-10);
}

// The test models, then every shipped robot model and description.
std::vector<std::string> model_files() {
  std::vector<std::string> files{data_file("arm7.xml"), data_file("floating_chain.xml"), data_file("tiny.urdf")};
  for (const std::string& file : shipped_robot_models()) files.push_back(file);
  return files;
}

INSTANTIATE_TEST_SUITE_P(Models, Dynamics, ::testing::ValuesIn(model_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           if (info.param.starts_with(wbtune::test::shipped_model_dir().string()))
                             return "shipped_" + wbtune::test::shipped_label(info.param);
                           std::string name = std::filesystem::path(info.param).filename().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(DynamicsHandComputed, PassiveForcesOfSpringsDampersAndTendon) {
  // arm7: j1 spring 2 N m/rad about 0.2 rad, damping 0.3 everywhere except j6 (0.1); the fixed
  // tendon L = q2 - 0.5 q4 has stiffness 1.5 about 0.1 and damping 0.2.
  const RobotModel model = RobotModel::load(data_file("arm7.xml"));
  RobotData data(model);
  Eigen::VectorXd qpos(7), qvel(7);
  qpos << 0.5, -0.4, 0.3, -0.9, 0.7, 0.2, -0.6;
  qvel << 0.3, -0.7, 0.2, 0.9, -0.4, 0.8, -0.5;
  set_and_update(model, data, qpos, qvel);
  Eigen::VectorXd expected = -0.3 * qvel;
  expected[5] = -0.1 * qvel[5];
  expected[0] += -2.0 * (qpos[0] - 0.2);
  const double length = qpos[1] - 0.5 * qpos[3], speed = qvel[1] - 0.5 * qvel[3];
  const double tendon_force = -1.5 * (length - 0.1) - 0.2 * speed;
  expected[1] += tendon_force;
  expected[3] += -0.5 * tendon_force;
  EXPECT_LT((data.passive_forces - expected).norm(), 1e-12) << data.passive_forces.transpose() << "\n"
                                                            << expected.transpose();
}

TEST(DynamicsHandComputed, PendulumMassMatrixAndGravity) {
  // A point-like mass on a massless rod: M = m l^2 (+ armature), g(q) = m g l sin(q).
  const auto dir = scratch_dir();
  const std::string file = write_file(dir / "pendulum.xml", R"(
<mujoco><option gravity="0 0 -9.81"/>
  <worldbody><body name="bob" pos="0 0 0">
    <joint name="swing" type="hinge" axis="0 1 0" armature="0.05"/>
    <inertial pos="0 0 -0.7" mass="2" diaginertia="1e-6 1e-6 1e-6"/>
  </body></worldbody></mujoco>)");
  const RobotModel model = RobotModel::load(file);
  RobotData data(model);
  Eigen::VectorXd q(1), qd(1);
  q << 0.4;
  qd << 0.0;
  set_and_update(model, data, q, qd);
  EXPECT_NEAR(data.mass_matrix(0, 0), 2 * 0.49 + 1e-6 + 0.05, 1e-12);
  EXPECT_NEAR(data.bias_forces[0], 2 * 9.81 * 0.7 * std::sin(0.4), 1e-12);
}

}  // namespace
}  // namespace wbtune::model::test
