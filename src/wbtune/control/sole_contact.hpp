#pragma once
// A flat foot in rigid contact: the points of a polygon on the sole (>= 3, any shape spanning
// an area; from the robot description or the defaults) carry 3-D forces inside linearised
// friction cones, and the sole frame does not accelerate. The 6-D frame acceleration is used
// instead of 3 rows per point because the point rows of one rigid foot are linearly dependent
// (rank 6 for 4 points), which a dual active-set solver cannot accept as equalities; for a
// foot at rest the two are the same constraint.
#include "wbtune/model/kinematics.hpp"
#include "wbtune/model/robot_model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wbtune::control {

struct ContactParameters {
  double friction = 1.0;       // Coulomb coefficient (reference implementation: 1.0)
  int faces = 4;               // faces of the linearised cone
  double min_normal_force = 0.0;  // N per point, >= 0 (unilateral)
};

// The reference implementation's 4 points per sole, in the sole frame (m).
std::vector<Eigen::Vector3d> default_sole_points();

// Points farther than this from the sole plane (|z| in the sole frame, m) are rejected; the
// same distance is the smallest width a polygon must have to count as spanning an area.
inline constexpr double kSolePlaneTolerance = 1e-6;
// Throws Error naming `contact`, the offending point index and its value unless the polygon
// has >= 3 finite points, all on the sole plane (z = 0), not all on one line. Any number and
// shape of points is allowed beyond that (the cone rows are per point).
void validate_sole_points(const std::string& contact, const std::string& frame,
                          const std::vector<Eigen::Vector3d>& points);

class SoleContact {
 public:
  SoleContact(const model::RobotModel& model, std::string name, const std::string& frame,
              std::vector<Eigen::Vector3d> points = default_sole_points(), ContactParameters parameters = {});

  // Recomputes Jacobians, drift and cone rows for the state last given to model::update().
  void update(const model::RobotModel& model, const model::RobotData& data);

  const std::string& name() const { return name_; }
  const model::Frame& frame() const { return frame_; }
  int point_count() const { return static_cast<int>(points_.size()); }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  const ContactParameters& parameters() const { return parameters_; }
  bool active() const { return active_; }
  void set_active(bool active) { active_ = active; }

  const model::Matrix6X& frame_jacobian() const { return frame_jacobian_; }
  const model::Vector6& frame_drift() const { return frame_drift_; }
  const model::Vector6& frame_velocity() const { return frame_velocity_; }
  // (3 * points) x nv: linear Jacobians of the points, stacked.
  const Eigen::MatrixXd& point_jacobians() const { return point_jacobians_; }
  // (faces + 1) x 3 per point, the same for all points of a flat sole: faces rows <= 0, then
  // the normal row >= min_normal_force.
  const Eigen::MatrixXd& cone_rows() const { return cone_rows_; }

 private:
  std::string name_;
  model::Frame frame_;
  std::vector<Eigen::Vector3d> points_;
  ContactParameters parameters_;
  bool active_ = true;
  model::Matrix6X frame_jacobian_;
  model::Vector6 frame_drift_ = model::Vector6::Zero(), frame_velocity_ = model::Vector6::Zero();
  Eigen::MatrixXd point_jacobians_;
  Eigen::MatrixXd cone_rows_;
};

}  // namespace wbtune::control
