#pragma once
// A scene model (MJCF: robot + environment) compiled once and shared by every trial that
// simulates it. Each Simulator works on its own mj_copyModel of it, so a trial may change its
// copy's parameters (payload masses) without touching the others. The shared model is never
// written after loading, so trials in several threads may copy it at once.
//
// The simulation leaves out the scene's visual-only geoms (contype = conaffinity = 0, e.g. a
// robot's visual meshes): they cannot touch anything, yet MuJoCo 2.2.2's broadphase sorts them
// with the others (measured with callgrind on the meshed iCub heavy-weight scene: +21 % of the
// instructions of mj_step, the broadphase's sort alone 2.4x). Renderers load the scene file
// themselves and keep them.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace wbtune::simulation {

struct Scene {
  std::string file;                      // as given, for messages
  std::shared_ptr<const mjModel> model;  // without visual-only geoms
};

// Loads and compiles an MJCF scene for simulation (MuJoCo's discardvisual); throws Error
// naming the file and MuJoCo's message.
Scene load_scene(const std::string& file);

}  // namespace wbtune::simulation
