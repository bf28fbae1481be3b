#include "wbtune/scenario/disturbances/payload.hpp"

#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/disturbances/scene_names.hpp"
#include "wbtune/scenario/scenario_reading.hpp"

namespace wbtune::scenario {

void PayloadSpec::prepare(TrialPreparation& trial) const {
  at_disturbance(*this, [&] {
    mjModel& scene = *trial.sim.mutable_scene_model();
    const int id = scene_body_id(scene, body);
    if (!(scene.body_mass[id] > 0.0))
      throw Error("body '" + body + "' has no mass in the scene, so its inertia cannot be scaled to the payload's");
    const double scale = mass / scene.body_mass[id];
    scene.body_mass[id] = mass;
    for (int k = 0; k < 3; ++k) scene.body_inertia[3 * id + k] *= scale;
    if (known_to_controller) {
      // One known force per payload body, so that several payloads add up.
      const mjtNum* g = trial.robot.mj()->opt.gravity;
      trial.controller.set_known_force("payload " + body, frame, offset, modelled_mass * Eigen::Vector3d(g[0], g[1], g[2]));
    }
    return 0;
  });
}

DisturbanceType payload_disturbance_type() {
  return {"payload", "a scene body's mass set; the controller told of it or not",
          [](const io::YamlMap& d, const Scenario&) -> std::unique_ptr<DisturbanceSpec> {
            auto p = std::make_unique<PayloadSpec>();
            p->body = d.text("body");
            p->mass = d.positive("mass");
            p->known_to_controller = d.boolean_or("known_to_controller", false);
            if (p->known_to_controller) {
              p->frame = d.text("frame");
              p->offset = read_position(d, "offset");
              p->modelled_mass = d.has("modelled_mass") ? d.positive("modelled_mass") : p->mass;
            } else {
              for (const char* key : {"frame", "offset", "modelled_mass"})
                if (d.has(key)) d.fail(key, "only applies with known_to_controller: true");
            }
            return p;
          }};
}

}  // namespace wbtune::scenario
