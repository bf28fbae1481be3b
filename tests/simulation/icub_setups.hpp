#pragma once
// The two task sets of the paper's experiments (reference implementation's gain table), on
// the iCub models (loaded from their robot descriptions, models/icub_*.robot.yaml): used by the
// closed-loop tests; the library itself names no robot's frames. Gains are the reference values unless noted in the .cpp (MuJoCo tuning).
#include "wbtune/control/com_task.hpp"
#include "wbtune/control/orientation_task.hpp"
#include "wbtune/control/position_task.hpp"
#include "wbtune/control/posture_task.hpp"
#include "wbtune/control/whole_body_controller.hpp"

namespace wbtune::control {

// Point controlled on the right hand: 5 cm along the hand frame's x axis (towards the fingers).
Eigen::Vector3d icub_hand_point_offset();

// Minimum-jerk blend s(t) from 0 to 1 over [0, duration], with its first two derivatives;
// constant outside. A tiny analytic profile for tests and benchmarks (the project's trajectory
// module does waypoint trajectories).
struct BlendSample {
  double s, ds, dds;
};
BlendSample minimum_jerk(double t, double duration);

struct FixedBaseReachingTasks {
  PostureTask* posture = nullptr;
  PostureTask* torso = nullptr;
  PositionTask* hand = nullptr;
};
// Obstacle-avoidance set: full posture to `qpos`, torso joints to 0, right hand point (x, y,
// z rows) held at its position in `qpos`.
FixedBaseReachingTasks add_fixed_base_reaching_tasks(const model::RobotModel& model, WholeBodyController& controller,
                                                     const Eigen::VectorXd& qpos);

struct BalancingTasks {
  PostureTask* posture = nullptr;
  ComTask* com = nullptr;
  PositionTask* torso = nullptr;
  PositionTask* hand = nullptr;                  // only with_hand
  OrientationTask* hand_orientation = nullptr;  // only with_hand
};
// Heavy-weight set on the floating robot: both sole contacts, CoM x-y, full posture with
// larger leg/torso weights, torso x-y, and optionally the right hand position + orientation,
// all referenced to the configuration `qpos`.
BalancingTasks add_balancing_tasks(const model::RobotModel& model, WholeBodyController& controller,
                                   const Eigen::VectorXd& qpos, bool with_hand);

}  // namespace wbtune::control
