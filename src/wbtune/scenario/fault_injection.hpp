#pragma once
// Test seam: forces one way a trial can fail into a running trial, through the path a real
// fault takes (the scene's state or applied forces, the controller's torque limits), so tests
// can check that each kind of failure ends as a failed trial with its reason and that the
// optimisation goes on. Only code sets it (run_with_fault below, which optim's
// TaskOptimizationOptions::inject_fault reaches); no scenario file or command-line flag does,
// and TrialRunner's public API does not offer it.
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/model/robot_model.hpp"
#include "wbtune/scenario/trial_runner.hpp"
#include "wbtune/simulation/simulator.hpp"

#include <string>

namespace wbtune::scenario {

enum class FaultKind {
  None,
  NonFiniteState,      // a robot joint's position in the scene becomes NaN
  InfeasibleQp,        // a limited joint rushes into its limit while every torque limit drops to 0.2 N m
  UnstableSimulation,  // a huge wrench on a robot body: MuJoCo's bad-qacc warning (and its reset)
  Fall,                // a sustained horizontal shove of twice the robot's weight (floating base only)
};
std::string to_string(FaultKind kind);

struct FaultInjection {
  FaultKind kind = FaultKind::None;
  double time = 0.5;  // s of trial time at (or after) which the fault strikes
};

// TrialRunner::run with `fault` forced into the trial (FaultKind::None: the same as run). Throws
// Error as run does, and when this robot cannot have the fault (FaultInjector).
TrialOutcome run_with_fault(const TrialRunner& runner, const Eigen::VectorXd& omega, const TrialLogFiles& logs,
                            const FaultInjection& fault);

// Applies one FaultInjection to one trial: built once the simulation is reset, called before
// every control step.
class FaultInjector {
 public:
  // Throws Error when this robot cannot have the fault (a fall needs a floating base, an
  // infeasible QP a joint with position limits).
  FaultInjector(const FaultInjection& fault, const model::RobotModel& robot, simulation::Simulator& sim,
                control::WholeBodyController& controller);
  void before_control(double trial_time);

 private:
  // The scene joint of the robot model's joint `robot_joint`.
  int scene_joint(int robot_joint) const;
  void strike();

  FaultInjection fault_;
  const model::RobotModel& robot_;
  simulation::Simulator& sim_;
  control::WholeBodyController& controller_;
  bool struck_ = false;
  int target_joint_ = -1;  // scene joint the fault acts on
  int target_body_ = -1;   // scene body the fault's wrench acts on
  double rush_position_ = 0.0;  // rad, for InfeasibleQp
  double shove_ = 0.0;          // N, for Fall
};

}  // namespace wbtune::scenario
