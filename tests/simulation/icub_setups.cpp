#include "icub_setups.hpp"

#include <algorithm>
#include <memory>

namespace wbtune::control {

Eigen::Vector3d icub_hand_point_offset() { return {0.05, 0.0, 0.0}; }

BlendSample minimum_jerk(double t, double duration) {
  if (t <= 0.0) return {0.0, 0.0, 0.0};
  if (t >= duration) return {1.0, 0.0, 0.0};
  const double u = t / duration, u2 = u * u, u3 = u2 * u;
  return {u3 * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - 2.0 * u + u2) / duration,
          60.0 * u * (1.0 - 3.0 * u + 2.0 * u2) / (duration * duration)};
}

namespace {
struct Reference {
  Eigen::Vector3d hand, com, torso;
  Eigen::Matrix3d hand_rotation;
};
Reference reference_at(const model::RobotModel& model, const Eigen::VectorXd& qpos, const PositionTask* hand,
                       const PositionTask* torso, const OrientationTask*) {
  model::RobotData data(model);
  model::set_state(model, data, qpos, Eigen::VectorXd::Zero(model.nv()));
  model::update(model, data);
  Reference r;
  r.hand = hand ? model::point_position(model, data, hand->frame(), hand->offset()) : Eigen::Vector3d::Zero();
  r.torso = torso ? model::point_position(model, data, torso->frame(), torso->offset()) : Eigen::Vector3d::Zero();
  r.com = model::com_position(model, data);
  r.hand_rotation = model::frame_pose(model, data, model.frame(model.description().right_hand_frame)).rotation;
  return r;
}
}  // namespace

FixedBaseReachingTasks add_fixed_base_reaching_tasks(const model::RobotModel& model, WholeBodyController& controller,
                                                     const Eigen::VectorXd& qpos) {
  FixedBaseReachingTasks t;
  t.posture = &controller.add_task(make_full_posture_task(model, 5.0));
  t.posture->set_weight(1e-4);
  t.posture->set_reference_from_qpos(qpos);
  t.torso = &controller.add_task(
      std::make_unique<PostureTask>(model, "torso_posture", std::vector<std::string>{"torso_pitch", "torso_roll", "torso_yaw"}, 30.0));
  t.torso->set_weight(0.01);
  t.torso->set_reference(Eigen::VectorXd::Zero(3));
  t.hand = &controller.add_task(std::make_unique<PositionTask>(model, "right_hand", model.description().right_hand_frame,
                                                               icub_hand_point_offset(), "xyz", 20.0));
  t.hand->set_weight(1.0);
  t.hand->set_reference(reference_at(model, qpos, t.hand, nullptr, nullptr).hand);
  return t;
}

BalancingTasks add_balancing_tasks(const model::RobotModel& model, WholeBodyController& controller,
                                   const Eigen::VectorXd& qpos, bool with_hand) {
  BalancingTasks t;
  controller.add_sole_contacts();
  t.com = &controller.add_task(std::make_unique<ComTask>(model, "xy", 50.0));
  t.com->set_weight(1.0);
  t.posture = &controller.add_task(make_full_posture_task(model, 5.0));
  t.posture->set_weight(1e-4);
  for (const char* side : {"l_", "r_"}) {
    const std::string s(side);
    t.posture->set_joint_weight(s + "ankle_pitch", 1.0);
    t.posture->set_joint_weight(s + "hip_roll", 0.1);
    t.posture->set_joint_weight(s + "hip_yaw", 0.1);
  }
  t.posture->set_joint_weight("torso_pitch", 0.1);
  t.posture->set_reference_from_qpos(qpos);
  t.torso = &controller.add_task(make_torso_position_task(model, "xy", 1.0, 2.0));
  t.torso->set_weight(0.001);
  if (with_hand) {
    t.hand = &controller.add_task(std::make_unique<PositionTask>(model, "right_hand", model.description().right_hand_frame,
                                                                 icub_hand_point_offset(), "xyz", 70.0));
    t.hand->set_weight(0.05);
    t.hand_orientation = &controller.add_task(
        std::make_unique<OrientationTask>(model, "right_hand_orientation", model.description().right_hand_frame, "xyz", 80.0));
    t.hand_orientation->set_weight(0.05);
  }
  const Reference r = reference_at(model, qpos, t.hand, t.torso, t.hand_orientation);
  t.com->set_reference(r.com);
  t.torso->set_reference(r.torso);
  if (with_hand) {
    t.hand->set_reference(r.hand);
    t.hand_orientation->set_reference(r.hand_rotation);
  }
  return t;
}

}  // namespace wbtune::control
