#include "wbtune/control/sole_contact.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/control/friction_cone.hpp"

#include <cmath>

namespace wbtune::control {

std::vector<Eigen::Vector3d> default_sole_points() {
  return {{-0.02, 0.02, 0.0}, {-0.02, -0.02, 0.0}, {0.06, 0.02, 0.0}, {0.06, -0.02, 0.0}};
}

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}
}  // namespace

SoleContact::SoleContact(const model::RobotModel& model, std::string name, const std::string& frame,
                         std::vector<Eigen::Vector3d> points, ContactParameters parameters)
    : name_(std::move(name)), frame_(model.frame(frame)), points_(std::move(points)), parameters_(parameters) {
  if (points_.empty()) throw Error("contact '" + name_ + "': no contact points given");
  for (const Eigen::Vector3d& p : points_)
    if (!p.allFinite()) throw Error("contact '" + name_ + "': contact point is not finite");
  if (!std::isfinite(parameters_.min_normal_force) || parameters_.min_normal_force < 0.0)
    throw Error("contact '" + name_ + "': min_normal_force " + number_text(parameters_.min_normal_force) +
                " must be finite and >= 0");
  frame_jacobian_.resize(6, model.nv());
  point_jacobians_.resize(3 * point_count(), model.nv());
  cone_rows_.resize(parameters_.faces + 1, 3);
  // Validates friction and faces now rather than at the first control step.
  linearised_friction_cone(Eigen::Matrix3d::Identity(), parameters_.friction, parameters_.faces,
                           cone_rows_.topRows(parameters_.faces));
}

void SoleContact::update(const model::RobotModel& model, const model::RobotData& data) {
  model::frame_jacobian(model, data, frame_, Eigen::Vector3d::Zero(), frame_jacobian_);
  frame_drift_ = model::frame_drift(model, data, frame_);
  frame_velocity_ = model::frame_velocity(model, data, frame_);
  const Eigen::Matrix3d rotation = model::frame_pose(model, data, frame_).rotation;
  // v_point = v_origin + w x (R r) = v_origin - [R r]x w: no extra Jacobian evaluation per point.
  for (int i = 0; i < point_count(); ++i)
    point_jacobians_.middleRows(3 * i, 3).noalias() =
        frame_jacobian_.topRows(3) - skew(rotation * points_[static_cast<std::size_t>(i)]) * frame_jacobian_.bottomRows(3);
  linearised_friction_cone(rotation, parameters_.friction, parameters_.faces, cone_rows_.topRows(parameters_.faces));
  cone_rows_.row(parameters_.faces) = rotation.col(2).transpose();
}

}  // namespace wbtune::control
