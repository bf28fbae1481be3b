// The linearised cone is inscribed in the Coulomb cone: everything it admits satisfies
// |f_t| <= mu f_n, and it admits every force with |f_t| <= mu cos(pi / faces) f_n.
#include "wbtune/common/error.hpp"
#include "wbtune/control/friction_cone.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>

namespace wbtune::control {
namespace {

TEST(FrictionCone, InscribedInTheCoulombConeForTiltedFrames) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int faces : {3, 4, 8}) {
    const double mu = 0.8;
    const Eigen::Matrix3d frame = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    Eigen::MatrixXd rows(faces, 3);
    linearised_friction_cone(frame, mu, faces, rows);
    int admitted = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d local(u(rng), u(rng), u(rng));
      const Eigen::Vector3d f = frame * local;
      const double tangential = local.head<2>().norm(), normal = local.z();
      const bool in_pyramid = (rows * f).maxCoeff() <= 0.0;
      if (in_pyramid) {
        ++admitted;
        EXPECT_LE(tangential, mu * normal + 1e-12) << "faces " << faces;
      }
      if (tangential <= mu * std::cos(std::numbers::pi / faces) * normal - 1e-9) {
        EXPECT_TRUE(in_pyramid) << "faces " << faces;
      }
    }
    EXPECT_GT(admitted, 500);
  }
}

TEST(FrictionCone, RejectsInvalidParameters) {
  Eigen::MatrixXd rows(4, 3);
  EXPECT_THROW(linearised_friction_cone(Eigen::Matrix3d::Identity(), 0.0, 4, rows), Error);
  EXPECT_THROW(linearised_friction_cone(Eigen::Matrix3d::Identity(), 1.0, 2, rows), Error);
  EXPECT_THROW(linearised_friction_cone(Eigen::Matrix3d::Identity(), 1.0, 5, rows), Error);
}

}  // namespace
}  // namespace wbtune::control
