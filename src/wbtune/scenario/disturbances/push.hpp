#pragma once
// Disturbance "push": an external force (and torque) on a scene body's centre of mass from a
// trial time for a duration, in world axes or in the body's own axes (turning with it), applied
// before every physics step of its window by a perturbation of the trial's simulator (all the
// trial's pushes in one: pushes on one body add up). The controller does not know it; it sees
// only its effect on the state.
#include "wbtune/scenario/disturbance.hpp"

namespace wbtune::scenario {

struct PushSpec final : DisturbanceSpec {
  std::string body;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m
  double time = 0.0;      // s of trial time
  double duration = 0.1;  // s, > 0
  bool body_axes = false;

  std::unique_ptr<DisturbanceSpec> clone() const override { return std::make_unique<PushSpec>(*this); }
  std::string type() const override { return "push"; }
  void prepare(TrialPreparation& trial) const override;
  std::unique_ptr<ActiveDisturbance> start(const TrialStart& trial) const override;
};

}  // namespace wbtune::scenario
