#include "wbtune/scenario/disturbances/push.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/disturbances/scene_names.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/scenario_reading.hpp"

namespace wbtune::scenario {

namespace {
// Far beyond any push a humanoid survives (the iCub weighs about 330 N), still finite for MuJoCo.
constexpr double kMaxForce = 1.0e5;   // N
constexpr double kMaxTorque = 1.0e4;  // N m
}  // namespace

void PushSpec::prepare(TrialPreparation& trial) const {
  at_disturbance(*this, [&] { return scene_body_id(*trial.sim.scene_model(), body); });
}

std::unique_ptr<ActiveDisturbance> PushSpec::start(const TrialStart& trial) const {
  // The simulator applies it at every physics step of [start, start + duration).
  trial.sim.add_push({body, force, torque, trial.start_time + time, duration, body_axes});
  return nullptr;
}

DisturbanceType push_disturbance_type() {
  return {"push", "a force/torque on a body from a time for a duration, world or body axes",
          [](const io::YamlMap& d, const Scenario& s) -> std::unique_ptr<DisturbanceSpec> {
            auto p = std::make_unique<PushSpec>();
            p->body = d.text("body");
            if (!d.has("force") && !d.has("torque")) d.fail("", "pushes with nothing: give force (N) or torque (N m) or both");
            if (d.has("force")) p->force = read_bounded_vector3(d, "force", kMaxForce, "N", "far beyond any push a robot survives");
            if (d.has("torque"))
              p->torque = read_bounded_vector3(d, "torque", kMaxTorque, "N m", "far beyond any push a robot survives");
            p->time = d.number("time");
            if (!(p->time >= 0.0 && p->time < s.termination.time_limit))
              d.fail("time", number_text(p->time) + " s is outside the trial, [0, termination.time_limit " +
                                 number_text(s.termination.time_limit) + ") s");
            p->duration = d.positive("duration");
            p->body_axes = d.choice_or("axes", {"world", "body"}, "world") == "body";
            return p;
          }};
}

}  // namespace wbtune::scenario
