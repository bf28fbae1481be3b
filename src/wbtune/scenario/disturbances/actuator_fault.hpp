#pragma once
// Disturbance "actuator": named joints weaker or slower than the controller assumes — a lower
// torque limit, a fraction of the commanded torque, a delay of whole control periods, applied
// on the torque path by a perturbation of the trial's simulator (all the trial's faults in one:
// faults on one joint compose, scales multiply, the lowest limit holds, delays add). The
// controller keeps its own torque limits and is not told.
#include "wbtune/scenario/disturbance.hpp"

#include <limits>

namespace wbtune::scenario {

struct ActuatorFaultSpec final : DisturbanceSpec {
  std::vector<std::string> joints;  // actuated joints of the robot model
  double torque_limit = std::numeric_limits<double>::infinity();  // N m
  double torque_scale = 1.0;
  int delay_periods = 0;

  std::unique_ptr<DisturbanceSpec> clone() const override { return std::make_unique<ActuatorFaultSpec>(*this); }
  std::string type() const override { return "actuator"; }
  void prepare(TrialPreparation& trial) const override;
};

}  // namespace wbtune::scenario
