#pragma once
// Kinematic quantities of frames and of the centre of mass, for the state last given to
// update(). Jacobians use the convention of robot_model.hpp (rows: linear, then angular;
// world axes). "Drift" is Jdot*qdot: the acceleration the point/frame has when qddot = 0.
#include "wbtune/model/robot_model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wbtune::model {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct Pose {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;  // frame axes in world coordinates
};

// Sets qpos/qvel (sizes checked; NaN or inf throws Error) without computing anything.
void set_state(const RobotModel& model, RobotData& data, const Eigen::VectorXd& qpos,
               const Eigen::VectorXd& qvel);

// Computes, for the current qpos/qvel, everything the functions below and dynamics.hpp read:
// positions, velocities, M, h, passive forces, and the velocity-product accelerations used by
// the drift terms. Call once per control step.
void update(const RobotModel& model, RobotData& data);

// `offset` is a point fixed in the frame, in frame coordinates (zero = frame origin).
Pose frame_pose(const RobotModel& model, const RobotData& data, const Frame& frame);
Eigen::Vector3d point_position(const RobotModel& model, const RobotData& data, const Frame& frame,
                               const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());
void frame_jacobian(const RobotModel& model, const RobotData& data, const Frame& frame,
                    const Eigen::Vector3d& offset, Matrix6X& jacobian);
Vector6 frame_velocity(const RobotModel& model, const RobotData& data, const Frame& frame,
                       const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());
Vector6 frame_drift(const RobotModel& model, const RobotData& data, const Frame& frame,
                    const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());

Eigen::Vector3d com_position(const RobotModel& model, const RobotData& data);
Eigen::Vector3d com_velocity(const RobotModel& model, const RobotData& data);
void com_jacobian(const RobotModel& model, const RobotData& data, Matrix3X& jacobian);
Eigen::Vector3d com_drift(const RobotModel& model, const RobotData& data);
double total_mass(const RobotModel& model);

}  // namespace wbtune::model
