#pragma once
// Linearised Coulomb friction cone for a point force f (world coordinates): a pyramid with
// `faces` faces inscribed in the true cone |f_t| <= mu f_n, so every force it admits is
// physically admissible (the circumscribed pyramid would admit slipping forces).
#include <Eigen/Core>

namespace wbtune::control {

// Fills `rows` (faces x 3) so that the cone is  rows * f <= 0. `contact_frame` columns are the
// two tangent directions and the normal (pointing out of the ground, into the robot).
void linearised_friction_cone(const Eigen::Matrix3d& contact_frame, double friction, int faces,
                              Eigen::Ref<Eigen::MatrixXd> rows);

}  // namespace wbtune::control
