#pragma once
// Controllers and references shared by the closed-loop tests live in icub_setups.hpp (test
// code: it names iCub's frames); this file adds only the test-side helpers.
#include "icub_setups.hpp"
#include "wbtune/simulation/simulator.hpp"
#include "wbtune/simulation/whole_body_control_law.hpp"

#include <gtest/gtest.h>

#include <string>

namespace wbtune::simulation::testing {

inline std::string model_path(const std::string& file) { return std::string(WBTUNE_SOURCE_DIR) + "/models/" + file; }

// Asserts, every control step, that the command respects the controller's torque limits.
inline void expect_torques_within_limits(const control::WholeBodyController& controller, const StepReport& report) {
  ASSERT_NE(report.command, nullptr);
  const Eigen::VectorXd& tau = *report.command;
  ASSERT_TRUE(tau.allFinite()) << "t = " << report.time;
  for (int j = 0; j < tau.size(); ++j) {
    ASSERT_GE(tau[j], controller.torque_lower()[j]) << "actuator " << j << " t = " << report.time;
    ASSERT_LE(tau[j], controller.torque_upper()[j]) << "actuator " << j << " t = " << report.time;
  }
}

}  // namespace wbtune::simulation::testing
