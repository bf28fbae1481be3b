#include "wbtune/scenario/disturbances/push.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/disturbances/scene_names.hpp"
#include "wbtune/scenario/scenario.hpp"
#include "wbtune/scenario/scenario_reading.hpp"
#include "wbtune/simulation/perturbation.hpp"

#include <cmath>

namespace wbtune::scenario {

namespace {
// Far beyond any push a humanoid survives (the iCub weighs about 330 N), still finite for MuJoCo.
constexpr double kMaxForce = 1.0e5;   // N
constexpr double kMaxTorque = 1.0e4;  // N m

// Every push of one trial, as one perturbation of its simulator: before every physics step the
// wrench (xfrc_applied) of each pushed body is cleared, then each push whose window
// [start, start + duration) holds the step's time adds its own, so that pushes on one body add
// up and a wrench set on another body by anything else stays.
class Pushes final : public simulation::Perturbation {
 public:
  // `start` in simulation time.
  void add(const PushSpec& p, int body, double start) {
    if (!p.force.allFinite() || !p.torque.allFinite() || !std::isfinite(start) || !(p.duration >= 0.0))
      throw Error("push on '" + p.body + "' needs finite force/torque/start and duration >= 0");
    pushes_.push_back({body, p.force, p.torque, start, p.duration, p.body_axes});
  }

  void before_physics(double t, mjData& data) override {
    for (const Push& p : pushes_)
      for (int k = 0; k < 6; ++k) data.xfrc_applied[6 * p.body + k] = 0.0;
    for (const Push& p : pushes_) {
      if (t < p.start || t >= p.start + p.duration) continue;
      mjtNum* wrench = data.xfrc_applied + 6 * p.body;
      Eigen::Vector3d force = p.force, torque = p.torque;
      if (p.body_axes) {  // xmat is the body's rotation, row-major: world = R * body
        const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rotation(data.xmat + 9 * p.body);
        force = rotation * force;
        torque = rotation * torque;
      }
      for (int k = 0; k < 3; ++k) {
        wrench[k] += force[k];
        wrench[3 + k] += torque[k];
      }
    }
  }

 private:
  struct Push {
    int body;  // scene body
    Eigen::Vector3d force, torque;
    double start, duration;
    bool body_axes;
  };
  std::vector<Push> pushes_;
};

}  // namespace

void PushSpec::prepare(TrialPreparation& trial) const {
  at_disturbance(*this, [&] { return scene_body_id(*trial.sim.scene_model(), body); });
}

std::unique_ptr<ActiveDisturbance> PushSpec::start(const TrialStart& trial) const {
  at_disturbance(*this, [&] {
    simulation::Simulator& sim = trial.sim;
    Pushes* pushes = sim.find_perturbation<Pushes>();
    if (!pushes) pushes = &static_cast<Pushes&>(sim.add_perturbation(std::make_unique<Pushes>()));
    pushes->add(*this, scene_body_id(*sim.scene_model(), body), trial.start_time + time);
    return 0;
  });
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
