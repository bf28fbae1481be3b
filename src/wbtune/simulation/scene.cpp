#include "wbtune/simulation/scene.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/markup_escape.hpp"

#include <cstring>
#include <filesystem>
#include <memory>

namespace wbtune::simulation {

namespace {

std::shared_ptr<const mjModel> shared(mjModel* model) {
  return std::shared_ptr<const mjModel>(model, [](const mjModel* m) { mj_deleteModel(const_cast<mjModel*>(m)); });
}

// The scene compiled as it is, for MuJoCo's own message naming the scene's file and line.
std::string direct_load_error(const std::string& file) {
  char error[1000] = "";
  if (mjModel* model = mj_loadXML(file.c_str(), nullptr, error, sizeof(error))) {
    mj_deleteModel(model);
    return "it loads on its own but not with discardvisual";
  }
  return error;
}

}  // namespace

Scene load_scene(const std::string& file) {
  // discardvisual is a compiler attribute of the file; a wrapper beside the scene, kept in
  // MuJoCo's virtual file system, sets it and includes the scene unchanged (relative paths
  // inside the scene resolve against the same folder).
  const std::filesystem::path path(file);
  const std::string wrapper_name = "wbtune_simulation_scene.xml";
  const std::string wrapper = "<mujoco><compiler discardvisual=\"true\"/><include file=\"" +
                              markup_escape(path.filename().string()) + "\"/></mujoco>";
  // mjVFS holds 2000 file names of 1000 bytes: on the heap, not on a worker thread's stack.
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), wrapper_name.c_str(), static_cast<int>(wrapper.size())) != 0)
    throw Error("scene '" + file + "': MuJoCo's virtual file system refused the loading wrapper");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), wrapper_name.c_str())], wrapper.data(), wrapper.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML((path.parent_path() / wrapper_name).string().c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model) throw Error("scene '" + file + "': MuJoCo could not load it: " + direct_load_error(file));
  return {file, shared(model)};
}

}  // namespace wbtune::simulation
