#pragma once
// Closed-loop simulation of the whole-body controller in a MuJoCo scene. The scene (robot +
// environment: floor, table, payload, mocap obstacle) is a separate model from the
// controller's robot-only model; states and torques are mapped by joint names.
//
// Timing: physics at the scene's timestep (1 ms for the iCub scenes); the controller runs
// every `control_period` and its torques are held in between (zero-order hold). No real-time
// pacing: the loop runs as fast as the CPU allows.
//
// A trial ends cleanly: MuJoCo warnings (e.g. bad qacc, after which MuJoCo resets its state),
// a non-finite state, a fall or a controller exception become a StepStatus, never a crash.
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/simulation/scene.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace wbtune::simulation {

struct SimulatorSettings {
  // 100 Hz, the paper's rate. Measured (bench control --period, hand rising 25 cm on the
  // fixed robot / reaching 10 cm while balancing): hand RMS error 0.99 / 1.73 mm at 100 Hz,
  // 0.52 / 1.76 mm at 200 Hz, 0.29 / 1.77 at 500 Hz, 0.24 / 1.78 at 1 kHz. The floating error
  // is set by the task weights, not the rate; the fixed-base gain from faster control is far
  // below the centimetre scale of the BO costs, while each doubling of the rate doubles the
  // controller's share of a trial's run time.
  double control_period = 0.01;
  // Fall detection (floating-base robots only): root below this height (m, world z) or its z
  // axis tilted past this angle (rad) from the vertical.
  double fall_height = 0.35;
  double fall_tilt = 0.7;
};

// A force/torque applied at a body's centre of mass (MuJoCo xfrc_applied) during
// [start, start + duration), in world axes or in the body's own axes (turning with it).
struct Push {
  std::string body;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  double start = 0.0;
  double duration = 0.0;
  bool body_axes = false;
};

// An actuator that is weaker or slower than the controller assumes: the torque reaching the
// joint is clamp(scale * tau(t - delay periods), -limit, limit), tau being the controller's
// command. The controller is not told (it keeps its own limits and its own model).
struct ActuatorFault {
  std::string joint;         // actuated joint of the robot model
  double torque_scale = 1.0; // in (0, 1]: fraction of the command delivered
  double torque_limit = std::numeric_limits<double>::infinity();  // N m, > 0
  int delay_periods = 0;     // control periods between a command and its effect, >= 0
};

enum class StepStatus { Ok, MujocoWarning, NonFiniteState, Fallen, ControllerFailure };
std::string to_string(StepStatus status);

struct StepReport {
  double time = 0.0;  // simulation time at the end of the control period
  StepStatus status = StepStatus::Ok;
  std::string message;
  const control::ControlOutput* control = nullptr;  // the command that was held
  double physics_us = 0.0;  // wall time of the physics steps of this period
  int physics_steps = 0;
};

class Simulator {
 public:
  // Loads the scene (MJCF); throws Error naming the file, or a robot joint/actuator that the
  // scene lacks. `controller` must outlive the simulator.
  Simulator(const std::string& scene_file, control::WholeBodyController& controller, SimulatorSettings settings = {});
  // Simulates a copy of an already compiled scene (load_scene), which it leaves untouched.
  Simulator(const Scene& scene, control::WholeBodyController& controller, SimulatorSettings settings = {});

  // Scene keyframe (all scene coordinates, e.g. the plate's mocap pose too), or qpos0 when empty.
  void reset(const std::string& scene_keyframe = {});
  // Writes the robot's coordinates into the scene (other bodies untouched), zero time offset kept.
  void set_robot_state(const control::RobotState& state);
  // The robot's state read from the scene, in the controller model's coordinates.
  const control::RobotState& robot_state();

  void add_push(Push push);
  // Throws Error for a joint without an actuator or values outside the ranges above. Several
  // faults on one joint compose (scales multiply, the lowest limit holds, delays add).
  void add_actuator_fault(const ActuatorFault& fault);

  // One control period: controller at the current state, then the physics steps with the
  // torques held. Once a step reports a non-Ok status the trial is over (further calls throw).
  const StepReport& step();
  // Steps until `duration` more seconds have passed or a step is not Ok. `before_control(t)`
  // runs before each controller call (set task references there); `after_step` may return
  // false to stop early. Returns the last report.
  const StepReport& run(double duration, const std::function<void(double)>& before_control = {},
                        const std::function<bool(const StepReport&)>& after_step = {});

  double time() const { return data_->time; }
  int physics_steps_per_control() const { return steps_per_control_; }
  const mjModel* scene_model() const { return model_.get(); }
  // For disturbances that change the scene's parameters (e.g. a payload's mass) before reset().
  mjModel* mutable_scene_model() { return model_.get(); }
  mjData* scene_data() { return data_.get(); }
  int scene_body(const std::string& name) const;  // throws Error for an unknown body
  // Pairs of robot geoms in contact in the current state, as "geom (body) / geom (body)".
  std::vector<std::string> robot_self_contacts() const;
  // The robot description's `collisions: environment` on this trial's scene: every colliding
  // robot geom gets contype 2 / conaffinity 1, so robot parts never touch each other and still
  // touch environment geoms whose contype has bit 1 (MuJoCo's default). Call before reset().
  void restrict_robot_collisions_to_environment();
  bool finished() const { return finished_; }

 private:
  int scene_joint(const mjModel* robot, int joint, const std::string& scene_file) const;
  static std::string joint_label(const mjModel* robot, int joint);
  struct Range {
    int robot, scene, size;
  };
  struct ActuatorMap {
    int scene_actuator;
    double ctrl_per_torque;  // ctrl = tau * this
    // Weakness and delay (ActuatorFault): identity unless a fault was added.
    double torque_scale = 1.0;
    double torque_limit = std::numeric_limits<double>::infinity();
    int delay_periods = 0;
  };
  void apply_pushes(double t);
  // The torque of robot actuator j that reaches the joint for the command `tau` of this period.
  double delivered_torque(std::size_t j, double tau);
  void fail(StepStatus status, std::string message);
  void check_fall();

  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  control::WholeBodyController& controller_;
  SimulatorSettings settings_;
  int steps_per_control_ = 1;
  std::vector<Range> qpos_map_, qvel_map_;
  std::vector<ActuatorMap> actuator_map_;
  int root_body_ = -1;  // scene body of the floating base, -1 for a fixed robot
  std::vector<bool> robot_body_;  // per scene body: one of the robot model's bodies (by name)
  std::vector<Push> pushes_;
  std::vector<int> push_bodies_;
  // Past commands of delayed actuators, newest last (one entry per control period).
  std::vector<std::deque<double>> command_history_;
  control::RobotState state_;
  StepReport report_;
  int warning_counts_[mjNWARNING] = {};
  bool finished_ = false;
};

}  // namespace wbtune::simulation
