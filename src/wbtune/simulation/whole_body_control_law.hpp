#pragma once
// control::WholeBodyController as the simulator's ControlLaw (control_law.hpp): the torques of
// its ControlOutput go to the simulator; the whole output (task errors, mode, QP status,
// timings) stays here for the caller to read after each step. The adapter lives on the
// simulation side, so the controller knows nothing of the simulator.
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/simulation/control_law.hpp"

namespace wbtune::simulation {

class WholeBodyControlLaw final : public ControlLaw {
 public:
  // `controller` must outlive the adapter.
  explicit WholeBodyControlLaw(control::WholeBodyController& controller) : controller_(controller) {}

  const model::RobotModel& model() const override { return controller_.model(); }
  const Eigen::VectorXd& command(const control::RobotState& state, double time) override {
    last_ = &controller_.compute(state, time);
    return last_->tau;
  }
  // The output of the last successful command (null before the first): after a step, the
  // output behind its StepReport::command.
  const control::ControlOutput* last_output() const { return last_; }

 private:
  control::WholeBodyController& controller_;
  const control::ControlOutput* last_ = nullptr;
};

}  // namespace wbtune::simulation
