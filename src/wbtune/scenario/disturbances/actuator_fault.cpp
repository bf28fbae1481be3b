#include "wbtune/scenario/disturbances/actuator_fault.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/model/name_suggestions.hpp"
#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/scenario_limits.hpp"
#include "wbtune/simulation/perturbation.hpp"

#include <algorithm>
#include <deque>
#include <span>

namespace wbtune::scenario {

namespace {

// Every actuator fault of one trial, as one perturbation of its simulator on the torque path:
// the torque reaching actuator j is clamp(scale * tau(t - delay periods), -limit, limit), tau
// being the controller's command. Several faults on one joint compose (scales multiply, the
// lowest limit holds, delays add) into one such law.
class ActuatorFaults final : public simulation::Perturbation {
 public:
  explicit ActuatorFaults(const model::RobotModel& robot)
      : joints_(robot.actuated_joint_names()), motors_(joints_.size()) {}

  // Throws Error for a joint without an actuator, a scale outside (0, 1], a limit <= 0 or a
  // negative delay.
  void add(const std::string& joint, double torque_scale, double torque_limit, int delay_periods) {
    const auto found = std::find(joints_.begin(), joints_.end(), joint);
    if (found == joints_.end()) throw Error("actuator fault on '" + joint + "', which is not an actuated joint");
    if (!(torque_scale > 0.0 && torque_scale <= 1.0))
      throw Error("actuator fault on '" + joint + "': torque_scale must lie in (0, 1]");
    if (!(torque_limit > 0.0)) throw Error("actuator fault on '" + joint + "': torque_limit must be > 0");
    if (delay_periods < 0) throw Error("actuator fault on '" + joint + "': delay must be >= 0");
    Motor& m = motors_[static_cast<std::size_t>(found - joints_.begin())];
    m.faulty = true;
    m.torque_scale *= torque_scale;
    m.torque_limit = std::min(m.torque_limit, torque_limit);
    m.delay_periods += delay_periods;
  }

  void on_torques(double /*time*/, std::span<double> torques) override {
    for (std::size_t j = 0; j < motors_.size(); ++j)
      if (motors_[j].faulty) torques[j] = delivered(motors_[j], torques[j]);
  }

  void reset() override {
    for (Motor& m : motors_) m.history.clear();
  }

 private:
  struct Motor {
    bool faulty = false;  // a healthy motor delivers the command unchanged
    double torque_scale = 1.0;
    double torque_limit = std::numeric_limits<double>::infinity();
    int delay_periods = 0;
    std::deque<double> history;  // past commands of a delayed motor, newest last (one per period)
  };

  static double delivered(Motor& m, double tau) {
    if (m.delay_periods > 0) {
      m.history.push_back(tau);
      // Until `delay` commands have gone by, the motor still holds the torque of the reset: none.
      const bool arrived = m.history.size() > static_cast<std::size_t>(m.delay_periods);
      tau = arrived ? m.history.front() : 0.0;
      if (arrived) m.history.pop_front();
    }
    return std::clamp(m.torque_scale * tau, -m.torque_limit, m.torque_limit);
  }

  std::vector<std::string> joints_;  // the robot model's actuated joints, in actuator order
  std::vector<Motor> motors_;
};

}  // namespace

void ActuatorFaultSpec::prepare(TrialPreparation& trial) const {
  at_disturbance(*this, [&] {
    const std::vector<std::string>& actuated = trial.robot.actuated_joint_names();
    ActuatorFaults* faults = trial.sim.find_perturbation<ActuatorFaults>();
    for (const std::string& joint : joints) {
      if (std::find(actuated.begin(), actuated.end(), joint) == actuated.end())
        throw Error("joints: '" + joint + "' is not an actuated joint of the robot model (nearest: " +
                    model::format_nearest_names(joint, actuated) + ")");
      if (!faults) faults = &static_cast<ActuatorFaults&>(trial.sim.add_perturbation(std::make_unique<ActuatorFaults>(trial.robot)));
      faults->add(joint, torque_scale, torque_limit, delay_periods);
    }
    return 0;
  });
}

DisturbanceType actuator_disturbance_type() {
  return {"actuator", "named joints weaker (torque_limit, torque_scale) or slower (delay) than the controller assumes",
          [](const io::YamlMap& d, const Scenario& s) -> std::unique_ptr<DisturbanceSpec> {
            auto a = std::make_unique<ActuatorFaultSpec>();
            d.limit_entries("joints", limits::kMaxNamedJoints, "a disturbance names each joint once");
            a->joints = d.texts("joints");
            if (a->joints.empty()) d.fail("joints", "is empty; name at least one actuated joint");
            if (!d.has("torque_limit") && !d.has("torque_scale") && !d.has("delay"))
              d.fail("", "changes nothing: give torque_limit (N m), torque_scale or delay (control periods)");
            if (d.has("torque_limit")) a->torque_limit = d.bounded("torque_limit", 1e-6, 1e6, "N m a motor still delivers");
            if (d.has("torque_scale")) a->torque_scale = d.bounded("torque_scale", 1e-6, 1.0, "the fraction of the command delivered");
            if (d.has("delay")) {
              a->delay_periods = d.integer("delay");
              const double steps = s.termination.time_limit / s.control_period;
              if (a->delay_periods < 0) d.fail("delay", "must be >= 0 control periods");
              if (a->delay_periods >= steps)
                d.fail("delay", std::to_string(a->delay_periods) + " control periods (" +
                                    number_text(a->delay_periods * s.control_period) +
                                    " s) is not shorter than the trial (termination.time_limit " +
                                    number_text(s.termination.time_limit) + " s): no command would ever arrive");
            }
            return a;
          }};
}

}  // namespace wbtune::scenario
