#include "wbtune/scenario/disturbances/scene_names.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/model/name_suggestions.hpp"

#include <vector>

namespace wbtune::scenario {

namespace {

int scene_id(const mjModel& scene, mjtObj type, int count, const std::string& kind, const std::string& name) {
  const int id = mj_name2id(&scene, type, name.c_str());
  if (id >= 0) return id;
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i)
    if (const char* n = mj_id2name(&scene, type, i)) names.emplace_back(n);
  throw Error("the scene has no " + kind + " '" + name + "' (nearest: " + model::format_nearest_names(name, names) + ")");
}

}  // namespace

int scene_body_id(const mjModel& scene, const std::string& name) { return scene_id(scene, mjOBJ_BODY, scene.nbody, "body", name); }
int scene_joint_id(const mjModel& scene, const std::string& name) { return scene_id(scene, mjOBJ_JOINT, scene.njnt, "joint", name); }

}  // namespace wbtune::scenario
