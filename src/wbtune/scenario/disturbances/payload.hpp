#pragma once
// Disturbance "payload": a scene body's mass set (its inertia scaled with it) — the paper's
// cube in the hand. The controller's robot model lacks it unless told, and then it may be told
// only an estimate (`modelled_mass`), leaving the difference unmodelled.
#include "wbtune/scenario/disturbance.hpp"

namespace wbtune::scenario {

struct PayloadSpec final : DisturbanceSpec {
  std::string body;    // scene body whose mass is set
  double mass = 1.0;   // kg
  // When told, the controller compensates the weight of `modelled_mass` (kg, default `mass`)
  // applied at `offset` (its centre of mass) in the robot frame `frame`.
  bool known_to_controller = false;
  double modelled_mass = 1.0;
  std::string frame;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();

  std::unique_ptr<DisturbanceSpec> clone() const override { return std::make_unique<PayloadSpec>(*this); }
  std::string type() const override { return "payload"; }
  void prepare(TrialPreparation& trial) const override;
};

}  // namespace wbtune::scenario
