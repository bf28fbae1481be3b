#pragma once
// Joint-space dynamics for the state last given to update() (kinematics.hpp):
//   M(q) qddot + h(q, qdot) - passive(q, qdot) = S tau + sum_c J_c^T f_c
// M, h and passive are the RobotData members; these helpers combine them.
#include "wbtune/model/robot_model.hpp"

#include <Eigen/Core>

namespace wbtune::model {

// Generalised force that produces `qddot` with no contacts: M qddot + h - passive (nv).
// `generalized_force` is resized to nv if needed.
void inverse_dynamics(const RobotModel& model, const RobotData& data, const Eigen::VectorXd& qddot,
                      Eigen::VectorXd& generalized_force);

// h - passive: everything but inertia on the left-hand side of the equations of motion (nv).
Eigen::VectorXd nonlinear_forces(const RobotData& data);

}  // namespace wbtune::model
