#pragma once
// Joint-space posture on a list of hinge/slide joints: the whole body without the floating
// base (full posture) or a few named joints (partial posture, e.g. the torso). One row per
// joint, each with its own weight. A is a row selection, so its Hessian term is diagonal.
#include "wbtune/control/task.hpp"

#include <memory>

namespace wbtune::control {

class PostureTask : public Task {
 public:
  PostureTask(const model::RobotModel& model, std::string name, const std::vector<std::string>& joints, double kp,
              double kd = -1.0);

  void update(const model::RobotModel& model, const model::RobotData& data) override;
  void accumulate(Eigen::Ref<Eigen::MatrixXd> hessian, Eigen::Ref<Eigen::VectorXd> gradient) const override;

  // Reference in the order of joint_names(); velocity/acceleration may be empty (zero).
  void set_reference(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity = {},
                     const Eigen::VectorXd& acceleration = {});
  // Takes the joint positions of a full qpos (e.g. a keyframe) as the reference, zero velocity.
  void set_reference_from_qpos(const Eigen::VectorXd& qpos);
  void set_joint_weight(const std::string& joint, double weight);

  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const std::vector<int>& dofs() const { return dofs_; }

 private:
  int row_of(const std::string& joint) const;
  std::vector<std::string> joint_names_;
  std::vector<int> dofs_, qpos_addresses_;
  int nq_ = 0;
  Eigen::VectorXd reference_position_, reference_velocity_, reference_acceleration_;
  Eigen::VectorXd zero_drift_;
};

// Names of every hinge/slide joint of the model (all joints but the floating base), in dof order.
std::vector<std::string> body_joint_names(const model::RobotModel& model);

std::unique_ptr<PostureTask> make_full_posture_task(const model::RobotModel& model, double kp, double kd = -1.0);

}  // namespace wbtune::control
