#pragma once
// Closed-loop simulation of a controller in a MuJoCo scene. The scene (robot + environment:
// floor, table, payload, mocap obstacle) is a separate model from the controller's robot-only
// model; states and torques are mapped by joint names. The simulator steps the controller
// through the small interface it owns (control_law.hpp) and knows no disturbance: those act
// through the perturbations registered with it (perturbation.hpp), on the torque path and on
// the external forces.
//
// Timing: physics at the scene's timestep (1 ms for the iCub scenes); the controller runs
// every `control_period` and its torques, after the perturbations' torque hooks, are held in
// between (zero-order hold); the perturbations' force hooks run before every physics step. No
// real-time pacing: the loop runs as fast as the CPU allows.
//
// A trial ends cleanly: MuJoCo warnings (e.g. bad qacc, after which MuJoCo resets its state),
// a non-finite state, a fall or a controller exception become a StepStatus, never a crash.
#include "wbtune/control/robot_state.hpp"
#include "wbtune/simulation/control_law.hpp"
#include "wbtune/simulation/perturbation.hpp"
#include "wbtune/simulation/scene.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <functional>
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

enum class StepStatus { Ok, MujocoWarning, NonFiniteState, Fallen, ControllerFailure };
std::string to_string(StepStatus status);

struct StepReport {
  double time = 0.0;  // simulation time at the end of the control period
  StepStatus status = StepStatus::Ok;
  std::string message;
  // The controller's command of the period (ControlLaw::command, before the perturbations'
  // torque hooks); null until the first. A step that failed before its physics keeps the last.
  const Eigen::VectorXd* command = nullptr;
  double physics_us = 0.0;  // wall time of the physics steps of this period
  int physics_steps = 0;
};

class Simulator {
 public:
  // Loads the scene (MJCF); throws Error naming the file, or a robot joint/actuator that the
  // scene lacks, or a controller whose model has an unnamed joint. `controller` must outlive the
  // simulator.
  Simulator(const std::string& scene_file, ControlLaw& controller, SimulatorSettings settings = {});
  // Simulates a copy of an already compiled scene (load_scene), which it leaves untouched.
  Simulator(const Scene& scene, ControlLaw& controller, SimulatorSettings settings = {});

  // Scene keyframe (all scene coordinates, e.g. the plate's mocap pose too), or qpos0 when empty.
  void reset(const std::string& scene_keyframe = {});
  // Writes the robot's coordinates into the scene (other bodies untouched), zero time offset kept.
  void set_robot_state(const control::RobotState& state);
  // The robot's state read from the scene, in the controller model's coordinates.
  const control::RobotState& robot_state();

  // Registers a perturbation (perturbation.hpp), owned by the simulator from now on; its hooks
  // run after those of the perturbations added before it. Returns it.
  Perturbation& add_perturbation(std::unique_ptr<Perturbation> perturbation);
  // The first perturbation added of type T, null if none: lets a disturbance type keep all its
  // instances in one perturbation (e.g. several faults on one motor compose).
  template <class T>
  T* find_perturbation() {
    for (const auto& p : perturbations_)
      if (auto* t = dynamic_cast<T*>(p.get())) return t;
    return nullptr;
  }

  // One control period: controller at the current state, the torque hooks, then the physics
  // steps (each after the force hooks) with the torques held. Once a step reports a non-Ok
  // status the trial is over (further calls throw).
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
  };
  void map_joints(const mjModel* robot, const std::string& scene_file);
  void map_actuators(const model::RobotModel& robot, const std::string& scene_file);
  // The command of this period through the torque hooks into the scene's ctrl; false (the
  // trial failed) when the controller threw.
  bool command_motors(const control::RobotState& state);
  // The physics steps of one period, each after the force hooks.
  void step_physics();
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
  ControlLaw& controller_;
  SimulatorSettings settings_;
  int steps_per_control_ = 1;
  std::vector<Range> qpos_map_, qvel_map_;
  std::vector<ActuatorMap> actuator_map_;
  int root_body_ = -1;  // scene body of the floating base, -1 for a fixed robot
  std::vector<bool> robot_body_;  // per scene body: one of the robot model's bodies (by name)
  std::vector<std::unique_ptr<Perturbation>> perturbations_;
  Eigen::VectorXd delivered_;  // nu: the command after the torque hooks
  control::RobotState state_;
  StepReport report_;
  int warning_counts_[mjNWARNING] = {};
  bool finished_ = false;
};

}  // namespace wbtune::simulation
