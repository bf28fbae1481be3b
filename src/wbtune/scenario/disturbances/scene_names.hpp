#pragma once
// Looking up the bodies and joints a disturbance names in the simulated scene, with the nearest
// names in the message when one is not there.
#include <mujoco/mujoco.h>

#include <string>

namespace wbtune::scenario {

// The scene's id of a body / joint; throws Error "the scene has no body 'x' (nearest: ...)".
int scene_body_id(const mjModel& scene, const std::string& name);
int scene_joint_id(const mjModel& scene, const std::string& name);

}  // namespace wbtune::scenario
