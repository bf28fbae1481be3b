#pragma once
// Tunable numbers of the whole-body controller. The defaults are the reference
// implementation's where it had one; the others were checked in closed loop on the MuJoCo
// iCub (tests/simulation, bench control).
#include "wbtune/qp/active_set_solver.hpp"

namespace wbtune::control {

struct ControllerSettings {
  // Regularisation of the weighted sum (the reference implementation's 1e-7 / 1e-8 / 1e-9).
  double acceleration_regularisation = 1e-7;
  double torque_regularisation = 1e-8;
  double force_regularisation = 1e-9;

  // Substitute the leg accelerations fixed by each sole contact (whole_body_formulation.hpp,
  // Variant::Reduced): same optimum, a smaller and faster QP.
  bool reduce_contact_chains = true;

  bool torque_limits = true;  // torque bounds as QP rows (the reference clamped after the QP)
  bool joint_limits = true;   // position/velocity limits as acceleration bounds
  // Time constant (s) with which a joint may approach a position limit: the acceleration
  // bounds steer qd towards (limit - q) / limit_horizon within limit_horizon / 4 (velocity
  // limits within the same response time). Must exceed 4 control periods.
  double limit_horizon = 0.05;

  // Feet that creep are pulled back to rest: contact acceleration = -gain * sole velocity.
  // Off by default: with MuJoCo's soft contacts the feet slipped < 1 mm in every test run.
  double contact_velocity_gain = 0.0;

  // Fallback 1: constraints that can conflict (contact accelerations, joint limits) become
  // penalties with this weight; torque limits, friction cones and the dynamics stay hard.
  double softened_contact_weight = 1e3;
  // Fallback 2 (softened QP failed too): gravity compensation minus this joint damping
  // (N m s / rad), clamped to the torque limits.
  double fallback_damping = 2.0;

  qp::ActiveSetSettings qp;
};

}  // namespace wbtune::control
