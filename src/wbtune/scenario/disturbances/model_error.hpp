#pragma once
// Disturbance "model_error": the simulated robot differs from the controller's model. Named
// scene bodies get their mass scaled and/or offset, their inertia scaled (by default with the
// mass: the same shape, denser) and their centre of mass moved; named scene joints get dry
// friction and viscous damping. The controller keeps its own model and knows none of it.
#include "wbtune/scenario/disturbance.hpp"

namespace wbtune::scenario {

struct ModelErrorSpec final : DisturbanceSpec {
  std::vector<std::string> bodies;
  double mass_scale = 1.0;     // > 0
  double mass_offset = 0.0;    // kg added after scaling; the mass must stay > 0
  double inertia_scale = 1.0;  // > 0; default: mass_scale
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();  // m, in the body frame
  std::vector<std::string> joints;
  double friction = 0.0;  // N m (MuJoCo frictionloss), added
  double damping = 0.0;   // N m s / rad, added

  std::unique_ptr<DisturbanceSpec> clone() const override { return std::make_unique<ModelErrorSpec>(*this); }
  std::string type() const override { return "model_error"; }
  void prepare(TrialPreparation& trial) const override;
};

}  // namespace wbtune::scenario
