#include "wbtune/control/posture_task.hpp"

#include "wbtune/common/error.hpp"

namespace wbtune::control {

std::vector<std::string> body_joint_names(const model::RobotModel& model) {
  const mjModel* m = model.mj();
  std::vector<std::string> names;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    if (name == nullptr) throw Error("posture task: joint " + std::to_string(j) + " of the robot model has no name");
    names.emplace_back(name);
  }
  return names;
}

std::unique_ptr<PostureTask> make_full_posture_task(const model::RobotModel& model, double kp, double kd) {
  return std::make_unique<PostureTask>(model, "posture", body_joint_names(model), kp, kd);
}

PostureTask::PostureTask(const model::RobotModel& model, std::string name, const std::vector<std::string>& joints,
                         double kp, double kd)
    : Task(name, static_cast<int>(joints.size()), model.nv(), kp, kd), joint_names_(joints), nq_(model.nq()) {
  for (const std::string& joint : joints) {
    for (const int dof : dofs_)
      if (dof == model.joint_dof(joint)) throw Error("posture task '" + this->name() + "': joint '" + joint + "' listed twice");
    dofs_.push_back(model.joint_dof(joint));
    qpos_addresses_.push_back(model.joint_qpos(joint));
  }
  for (std::size_t row = 0; row < dofs_.size(); ++row) A_(static_cast<Eigen::Index>(row), dofs_[row]) = 1.0;
  reference_position_ = Eigen::VectorXd::Zero(dimension());
  reference_velocity_ = Eigen::VectorXd::Zero(dimension());
  reference_acceleration_ = Eigen::VectorXd::Zero(dimension());
  zero_drift_ = Eigen::VectorXd::Zero(dimension());
}

void PostureTask::set_reference(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity,
                                const Eigen::VectorXd& acceleration) {
  const auto check = [&](const Eigen::VectorXd& v, const char* what, bool may_be_empty) {
    if (may_be_empty && v.size() == 0) return;
    if (v.size() != dimension())
      throw Error("posture task '" + name() + "': reference " + what + " has " + std::to_string(v.size()) +
                  " entries, expected " + std::to_string(dimension()));
    if (!v.allFinite()) throw Error("posture task '" + name() + "': reference " + what + " must be finite");
  };
  check(position, "position", false);
  check(velocity, "velocity", true);
  check(acceleration, "acceleration", true);
  reference_position_ = position;
  if (velocity.size() == 0) reference_velocity_.setZero(); else reference_velocity_ = velocity;
  if (acceleration.size() == 0) reference_acceleration_.setZero(); else reference_acceleration_ = acceleration;
}

void PostureTask::set_reference_from_qpos(const Eigen::VectorXd& qpos) {
  if (qpos.size() != nq_)
    throw Error("posture task '" + name() + "': qpos has " + std::to_string(qpos.size()) + " entries, expected " +
                std::to_string(nq_));
  Eigen::VectorXd position(dimension());
  for (std::size_t row = 0; row < qpos_addresses_.size(); ++row)
    position[static_cast<Eigen::Index>(row)] = qpos[qpos_addresses_[row]];
  set_reference(position);
}

int PostureTask::row_of(const std::string& joint) const {
  for (std::size_t row = 0; row < joint_names_.size(); ++row)
    if (joint_names_[row] == joint) return static_cast<int>(row);
  throw Error("posture task '" + name() + "': joint '" + joint + "' is not part of the task");
}

void PostureTask::set_joint_weight(const std::string& joint, double weight) { set_row_weight(row_of(joint), weight); }

void PostureTask::update(const model::RobotModel&, const model::RobotData& data) {
  const mjData* d = data.mj();
  for (std::size_t row = 0; row < dofs_.size(); ++row) {
    const auto r = static_cast<Eigen::Index>(row);
    error_[r] = reference_position_[r] - d->qpos[qpos_addresses_[row]];
    error_rate_[r] = reference_velocity_[r] - d->qvel[dofs_[row]];
  }
  apply_law(reference_acceleration_, zero_drift_);
}

void PostureTask::accumulate(Eigen::Ref<Eigen::MatrixXd> hessian, Eigen::Ref<Eigen::VectorXd> gradient) const {
  for (std::size_t row = 0; row < dofs_.size(); ++row) {
    const auto r = static_cast<Eigen::Index>(row);
    hessian(dofs_[row], dofs_[row]) += weights_[r];
    gradient[dofs_[row]] -= weights_[r] * b_[r];
  }
}

}  // namespace wbtune::control
