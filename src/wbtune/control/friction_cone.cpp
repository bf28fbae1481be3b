#include "wbtune/control/friction_cone.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace wbtune::control {

void linearised_friction_cone(const Eigen::Matrix3d& contact_frame, double friction, int faces,
                              Eigen::Ref<Eigen::MatrixXd> rows) {
  if (faces < 3) throw Error("friction cone: " + std::to_string(faces) + " faces, expected at least 3");
  if (!std::isfinite(friction) || friction <= 0.0)
    throw Error("friction cone: friction coefficient " + number_text(friction) + " must be finite and > 0");
  if (rows.rows() != faces || rows.cols() != 3) throw Error("friction cone: row block has the wrong size");
  const Eigen::Vector3d t1 = contact_frame.col(0), t2 = contact_frame.col(1), n = contact_frame.col(2);
  // Face k has its outward normal at angle 2 pi k / faces in the tangent plane; the inscribed
  // polygon's faces lie at distance mu cos(pi / faces) f_n from the cone axis.
  const double reach = friction * std::cos(std::numbers::pi / faces);
  for (int k = 0; k < faces; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / faces;
    rows.row(k) = (std::cos(angle) * t1 + std::sin(angle) * t2 - reach * n).transpose();
  }
}

}  // namespace wbtune::control
