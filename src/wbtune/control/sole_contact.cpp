#include "wbtune/control/sole_contact.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/control/friction_cone.hpp"

#include <algorithm>
#include <cmath>

namespace wbtune::control {

std::vector<Eigen::Vector3d> default_sole_points() {
  return {{-0.02, 0.02, 0.0}, {-0.02, -0.02, 0.0}, {0.06, 0.02, 0.0}, {0.06, -0.02, 0.0}};
}

namespace {
std::string point_text(const std::vector<Eigen::Vector3d>& points, std::size_t i) {
  const Eigen::Vector3d& p = points[i];
  return "point " + std::to_string(i) + " (" + number_text(p.x()) + ", " + number_text(p.y()) + ", " +
         number_text(p.z()) + ")";
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}
}  // namespace

void validate_sole_points(const std::string& contact, const std::string& frame,
                          const std::vector<Eigen::Vector3d>& points) {
  const std::string where = "contact '" + contact + "' (frame '" + frame + "'): ";
  if (points.size() < 3)
    throw Error(where + std::to_string(points.size()) +
                " contact points given; a sole polygon needs at least 3, not all on one line");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw Error(where + point_text(points, i) + " is not finite");
    if (std::abs(points[i].z()) > kSolePlaneTolerance)
      throw Error(where + point_text(points, i) + " is off the sole plane: z = " + number_text(points[i].z()) +
                  " m, expected |z| <= " + number_text(kSolePlaneTolerance) + " m in the sole frame");
  }
  // Collinear (or coincident) points carry no moment about their line: the sole would tip.
  // Width of the set = largest distance of a point from the line through point 0 and the
  // point farthest from it.
  std::size_t far = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - points[0]).norm() > (points[far] - points[0]).norm()) far = i;
  const Eigen::Vector2d axis = (points[far] - points[0]).head<2>();
  double width = 0.0;
  if (axis.norm() > kSolePlaneTolerance)
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector2d r = (p - points[0]).head<2>();
      width = std::max(width, std::abs(axis.x() * r.y() - axis.y() * r.x()) / axis.norm());
    }
  if (width <= kSolePlaneTolerance)
    throw Error(where + "the " + std::to_string(points.size()) + " contact points span no area: all lie within " +
                number_text(kSolePlaneTolerance) + " m of the line through " + point_text(points, 0) + " and " +
                point_text(points, far));
}

SoleContact::SoleContact(const model::RobotModel& model, std::string name, const std::string& frame,
                         std::vector<Eigen::Vector3d> points, ContactParameters parameters)
    : name_(std::move(name)), frame_(model.frame(frame)), points_(std::move(points)), parameters_(parameters) {
  validate_sole_points(name_, frame, points_);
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
