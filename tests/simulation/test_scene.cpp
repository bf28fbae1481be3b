// Scenes compiled once for simulation: visual-only geoms left out, everything else as MuJoCo
// compiles the file itself, each simulator on its own copy, errors naming the file.
#include "closed_loop_setup.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/simulation/scene.hpp"

#include <gmock/gmock.h>

#include <filesystem>
#include <fstream>

namespace wbtune::simulation {
namespace {

using testing::model_path;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

int visual_only_geoms(const mjModel* m) {
  int n = 0;
  for (int g = 0; g < m->ngeom; ++g) n += m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0;
  return n;
}

TEST(Scene, LeavesOutVisualOnlyGeomsAndKeepsEverythingThatSimulates) {
  char error[1000] = "";
  const std::unique_ptr<mjModel, ModelDeleter> full(
      mj_loadXML(model_path("scene_heavy_weight.xml").c_str(), nullptr, error, sizeof error));
  ASSERT_TRUE(full) << error;
  const Scene scene = load_scene(model_path("scene_heavy_weight.xml"));
  const mjModel* m = scene.model.get();
  ASSERT_GT(visual_only_geoms(full.get()), 30);  // the robot's meshes
  EXPECT_EQ(visual_only_geoms(m), 0);
  EXPECT_EQ(m->ngeom, full->ngeom - visual_only_geoms(full.get()));
  EXPECT_EQ(m->nbody, full->nbody);
  EXPECT_EQ(m->njnt, full->njnt);
  EXPECT_EQ(m->nu, full->nu);
  EXPECT_EQ(m->neq, full->neq);
  EXPECT_EQ(m->nkey, full->nkey);
  for (int b = 0; b < m->nbody; ++b) EXPECT_EQ(m->body_mass[b], full->body_mass[b]) << b;

  // Both compile to the same physics: 300 steps from the standing keyframe, passive torques, end
  // in the same state to round-off (the contact geoms are the same, in the same order).
  mjData* a = mj_makeData(full.get());
  mjData* b = mj_makeData(m);
  mj_resetDataKeyframe(full.get(), a, 0);
  mj_resetDataKeyframe(m, b, 0);
  for (int k = 0; k < 300; ++k) {
    mj_step(full.get(), a);
    mj_step(m, b);
  }
  double difference = 0.0;
  for (int i = 0; i < m->nq; ++i) difference = std::max(difference, std::abs(a->qpos[i] - b->qpos[i]));
  EXPECT_LT(difference, 1e-9);
  EXPECT_GT(std::abs(a->qpos[2] - full->key_qpos[2]), 1e-4);  // it did move (it falls without control)
  mj_deleteData(a);
  mj_deleteData(b);
}

TEST(Scene, EachSimulatorChangesOnlyItsOwnCopy) {
  const model::RobotModel robot = model::RobotModel::load_description(model_path("icub_floating.robot.yaml"));
  const Scene scene = load_scene(model_path("scene_heavy_weight.xml"));
  control::WholeBodyController controller(robot);
  WholeBodyControlLaw law(controller);
  Simulator first(scene, law);
  Simulator second(scene, law);
  const int payload = first.scene_body("payload");
  const double mass = scene.model->body_mass[payload];
  first.mutable_scene_model()->body_mass[payload] = 2.0 * mass;
  EXPECT_EQ(scene.model->body_mass[payload], mass);
  EXPECT_EQ(second.scene_model()->body_mass[payload], mass);
}

TEST(Scene, ErrorsNameTheFileAndMujocosReason) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wbtune_scene_errors";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "broken scene.xml") << "<mujoco><worldbody><geom type=\"sphere\"/></worldbody>";
  try {
    (void)load_scene((dir / "broken scene.xml").string());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("broken scene.xml"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("MuJoCo could not load it"));
    EXPECT_THAT(e.what(), ::testing::Not(::testing::HasSubstr("wbtune_simulation_scene")));
  }
  EXPECT_THROW((void)load_scene((dir / "absent.xml").string()), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wbtune::simulation
