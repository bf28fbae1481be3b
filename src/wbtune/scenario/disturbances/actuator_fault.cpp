#include "wbtune/scenario/disturbances/actuator_fault.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/model/name_suggestions.hpp"
#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/scenario_limits.hpp"

#include <algorithm>

namespace wbtune::scenario {

void ActuatorFaultSpec::prepare(TrialPreparation& trial) const {
  at_disturbance(*this, [&] {
    const std::vector<std::string>& actuated = trial.robot.actuated_joint_names();
    for (const std::string& joint : joints) {
      if (std::find(actuated.begin(), actuated.end(), joint) == actuated.end())
        throw Error("joints: '" + joint + "' is not an actuated joint of the robot model (nearest: " +
                    model::format_nearest_names(joint, actuated) + ")");
      trial.sim.add_actuator_fault({joint, torque_scale, torque_limit, delay_periods});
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
