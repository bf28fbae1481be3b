#pragma once
// A perturbation of the simulated robot that the controller is not told of, acting on the
// paths the simulator owns: the torques between the controller's command and the motors, and
// the external forces on the scene before each physics step. The simulator knows only this
// interface; what a perturbation does (a push, a weak or late motor, ...) lives with the
// disturbance that registers it (scenario/disturbances/), so a new one needs no simulator edit.
#include <mujoco/mujoco.h>

#include <span>

namespace wbtune::simulation {

class Perturbation {
 public:
  virtual ~Perturbation() = default;
  // Once per control period, after the controller's command and before it is held for the
  // period: may change `torques` (robot actuator order, N m) in place. `time` is the
  // simulation time at the start of the period. Perturbations run in the order added.
  virtual void on_torques(double /*time*/, std::span<double> /*torques*/) {}
  // Before every physics step, at the simulation time of that step: may set the scene's
  // applied forces (xfrc_applied, qfrc_applied). In the order added.
  virtual void before_physics(double /*time*/, mjData& /*scene_data*/) {}
  // At Simulator::reset(): back to the state of a new trial (e.g. forget past commands).
  virtual void reset() {}
};

}  // namespace wbtune::simulation
