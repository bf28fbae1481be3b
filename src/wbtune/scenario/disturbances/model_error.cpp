#include "wbtune/scenario/disturbances/model_error.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/scenario/disturbance_registry.hpp"
#include "wbtune/scenario/disturbances/scene_names.hpp"
#include "wbtune/scenario/scenario_limits.hpp"
#include "wbtune/scenario/scenario_reading.hpp"

namespace wbtune::scenario {

namespace {

void change_body(mjModel& scene, const ModelErrorSpec& e, const std::string& name) {
  const int id = scene_body_id(scene, name);
  const double mass = e.mass_scale * scene.body_mass[id] + e.mass_offset;
  if (!(mass > 0.0))
    throw Error("body '" + name + "': its mass " + number_text(scene.body_mass[id]) + " kg would become " + number_text(mass) +
                " kg; a mass must stay > 0 (mass_scale " + number_text(e.mass_scale) + ", mass_offset " +
                number_text(e.mass_offset) + " kg)");
  scene.body_mass[id] = mass;
  for (int k = 0; k < 3; ++k) {
    scene.body_inertia[3 * id + k] *= e.inertia_scale;
    scene.body_ipos[3 * id + k] += e.com_offset(k);
  }
}

void change_joint(mjModel& scene, const ModelErrorSpec& e, const std::string& name) {
  const int id = scene_joint_id(scene, name);
  const int type = scene.jnt_type[id];
  const int dofs = type == mjJNT_FREE ? 6 : type == mjJNT_BALL ? 3 : 1;
  for (int k = 0; k < dofs; ++k) {
    scene.dof_frictionloss[scene.jnt_dofadr[id] + k] += e.friction;
    scene.dof_damping[scene.jnt_dofadr[id] + k] += e.damping;
  }
}

std::vector<std::string> read_names(const io::YamlMap& d, const std::string& key) {
  if (!d.has(key)) return {};
  d.limit_entries(key, limits::kMaxNamedJoints, "each name is one body or joint of the robot");
  std::vector<std::string> names = d.texts(key);
  if (names.empty()) d.fail(key, "is empty; name at least one or leave the key out");
  return names;
}

void read_body_errors(const io::YamlMap& d, ModelErrorSpec& e) {
  if (!d.has("bodies")) {
    for (const char* key : {"mass_scale", "mass_offset", "inertia_scale", "com_offset"})
      if (d.has(key)) d.fail(key, "applies to the bodies named in 'bodies', and there is none");
    return;
  }
  e.mass_scale = d.has("mass_scale") ? d.bounded("mass_scale", 1e-3, 1e3, "a factor on a body's mass") : 1.0;
  e.mass_offset = d.has("mass_offset") ? d.bounded("mass_offset", -1e3, 1e3, "kg added to a body") : 0.0;
  e.inertia_scale = d.has("inertia_scale") ? d.bounded("inertia_scale", 1e-3, 1e3, "a factor on a body's inertia") : e.mass_scale;
  if (d.has("com_offset")) e.com_offset = read_position(d, "com_offset");
}

void read_joint_errors(const io::YamlMap& d, ModelErrorSpec& e) {
  if (!d.has("joints")) {
    for (const char* key : {"friction", "damping"})
      if (d.has(key)) d.fail(key, "applies to the joints named in 'joints', and there is none");
    return;
  }
  e.friction = d.has("friction") ? d.bounded("friction", 0.0, 1e4, "N m of dry friction") : 0.0;
  e.damping = d.has("damping") ? d.bounded("damping", 0.0, 1e4, "N m s/rad of damping") : 0.0;
}

}  // namespace

void ModelErrorSpec::prepare(TrialPreparation& trial) const {
  at_disturbance(*this, [&] {
    mjModel& scene = *trial.sim.mutable_scene_model();
    for (const std::string& b : bodies) change_body(scene, *this, b);
    for (const std::string& j : joints) change_joint(scene, *this, j);
    return 0;
  });
}

DisturbanceType model_error_disturbance_type() {
  return {"model_error", "simulated bodies heavier/lighter, inertias, centres of mass, joint friction the controller does not know",
          [](const io::YamlMap& d, const Scenario&) -> std::unique_ptr<DisturbanceSpec> {
            auto e = std::make_unique<ModelErrorSpec>();
            e->bodies = read_names(d, "bodies");
            e->joints = read_names(d, "joints");
            if (e->bodies.empty() && e->joints.empty()) d.fail("", "changes nothing: name bodies, joints or both");
            read_body_errors(d, *e);
            read_joint_errors(d, *e);
            return e;
          }};
}

}  // namespace wbtune::scenario
