#pragma once
// Disturbance "obstacle": a mocap body of the scene teleported into place at a trial time, at
// an offset (world axes) from a trajectory task's start point — the paper's plate that appears
// above the hand.
#include "wbtune/scenario/disturbance.hpp"

namespace wbtune::scenario {

struct ObstacleSpec final : DisturbanceSpec {
  std::string body;     // mocap body of the scene
  double time = 1.0;    // s of trial time
  std::string task;     // its position is relative to this task's start point ...
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // ... plus this offset (world axes, m)

  std::unique_ptr<DisturbanceSpec> clone() const override { return std::make_unique<ObstacleSpec>(*this); }
  std::string type() const override { return "obstacle"; }
  std::unique_ptr<ActiveDisturbance> start(const TrialStart& trial) const override;
};

}  // namespace wbtune::scenario
