#include "wbtune/scenario/fault_injection.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <cmath>
#include <limits>

namespace wbtune::scenario {

std::string to_string(FaultKind kind) {
  static const EnumNames<FaultKind> names{{FaultKind::None, "none"},
                                          {FaultKind::NonFiniteState, "non_finite_state"},
                                          {FaultKind::InfeasibleQp, "infeasible_qp"},
                                          {FaultKind::UnstableSimulation, "unstable_simulation"},
                                          {FaultKind::Fall, "fall"}};
  return names.name(kind);
}

namespace {

// The same state as the control module's infeasible-QP case: 1 cm before the upper limit at
// 10 rad/s, stopping needs v^2 / (2 d) = 5000 rad/s^2, far more than 0.2 N m gives any joint.
constexpr double kRushMargin = 0.01;       // rad before the limit
constexpr double kRushVelocity = 10.0;     // rad/s towards it
constexpr double kWeakTorque = 0.2;        // N m, every actuator
// Far above MuJoCo's mjMAXVAL (1e10) once divided by any body's inertia.
constexpr double kHugeWrench = 1e15;

}  // namespace

FaultInjector::FaultInjector(const FaultInjection& fault, const model::RobotModel& robot, simulation::Simulator& sim,
                             control::WholeBodyController& controller)
    : fault_(fault), robot_(robot), sim_(sim), controller_(controller) {
  if (fault_.kind == FaultKind::None) return;
  if (!std::isfinite(fault_.time) || fault_.time < 0.0)
    throw Error("fault injection: time " + number_text(fault_.time) + " must be finite and >= 0");
  const mjModel* rm = robot_.mj();
  const std::vector<int>& dofs = robot_.actuated_dofs();
  if (dofs.empty()) throw Error("fault injection: the robot has no actuated joint");
  switch (fault_.kind) {
    case FaultKind::None: break;
    case FaultKind::NonFiniteState:
    case FaultKind::UnstableSimulation:
      target_joint_ = scene_joint(rm->dof_jntid[dofs.front()]);
      target_body_ = sim_.scene_model()->jnt_bodyid[target_joint_];
      break;
    case FaultKind::InfeasibleQp:
      for (int dof : dofs)
        if (std::isfinite(robot_.position_upper()[dof])) {
          target_joint_ = scene_joint(rm->dof_jntid[dof]);
          rush_position_ = robot_.position_upper()[dof] - kRushMargin;
          break;
        }
      if (target_joint_ < 0) throw Error("fault injection: infeasible_qp needs an actuated joint with position limits");
      break;
    case FaultKind::Fall: {
      if (!robot_.floating_base()) throw Error("fault injection: fall needs a floating-base robot (a fixed one cannot fall)");
      for (int j = 0; j < rm->njnt; ++j)
        if (rm->jnt_type[j] == mjJNT_FREE) target_body_ = sim_.scene_model()->jnt_bodyid[scene_joint(j)];
      const mjModel* scene = sim_.scene_model();
      const double g = std::abs(scene->opt.gravity[2]);
      shove_ = 2.0 * scene->body_subtreemass[target_body_] * g;
      break;
    }
  }
}

TrialOutcome run_with_fault(const TrialRunner& runner, const Eigen::VectorXd& omega, const TrialLogFiles& logs,
                            const FaultInjection& fault) {
  return runner.run_trial(omega, logs, {}, &fault);
}

int FaultInjector::scene_joint(int robot_joint) const {
  const char* name = mj_id2name(robot_.mj(), mjOBJ_JOINT, robot_joint);
  const int id = name ? mj_name2id(sim_.scene_model(), mjOBJ_JOINT, name) : -1;
  if (id < 0) throw Error("fault injection: robot joint " + std::to_string(robot_joint) + " is not in the scene");
  return id;
}

void FaultInjector::before_control(double trial_time) {
  if (fault_.kind == FaultKind::None || trial_time < fault_.time) return;
  if (!struck_) strike();
  struck_ = true;
  // The shove lasts: the push disturbance clears only the wrenches of the bodies it pushes.
  if (fault_.kind == FaultKind::Fall) sim_.scene_data()->xfrc_applied[6 * target_body_] = shove_;
}

void FaultInjector::strike() {
  const mjModel* scene = sim_.scene_model();
  mjData* data = sim_.scene_data();
  switch (fault_.kind) {
    case FaultKind::None:
    case FaultKind::Fall: break;
    case FaultKind::NonFiniteState:
      data->qpos[scene->jnt_qposadr[target_joint_]] = std::numeric_limits<double>::quiet_NaN();
      break;
    case FaultKind::InfeasibleQp: {
      data->qpos[scene->jnt_qposadr[target_joint_]] = rush_position_;
      data->qvel[scene->jnt_dofadr[target_joint_]] = kRushVelocity;
      const Eigen::VectorXd weak = Eigen::VectorXd::Constant(robot_.nu(), kWeakTorque);
      controller_.set_torque_limits((-weak).cwiseMax(controller_.torque_lower()), weak.cwiseMin(controller_.torque_upper()));
      break;
    }
    case FaultKind::UnstableSimulation:
      for (int k = 0; k < 6; ++k) data->xfrc_applied[6 * target_body_ + k] = kHugeWrench * (1.0 + k);
      break;
  }
}

}  // namespace wbtune::scenario
