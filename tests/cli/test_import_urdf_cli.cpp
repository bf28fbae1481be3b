// `wbtune import-urdf`: a described URDF becomes an MJCF that MuJoCo loads, with the motors the
// description asks for; a placeholder effort without a torque limit and an MJCF model are
// refused with messages that say what to do.
#include "wbtune_process.hpp"

#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include <array>
#include <fstream>

namespace wbtune::cli::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kUrdf = std::string(WBTUNE_SOURCE_DIR) + "/tests/model/data/humanoid_ish.urdf";

std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

TEST(ImportUrdfCli, WritesAnMjcfWithOneMotorPerJointAndTheDescribedBase) {
  const fs::path dir = fresh_dir("import_urdf_ok");
  const std::string description = write(dir / "robot.robot.yaml", "model: " + kUrdf +
                                                                       "\nbase: floating\nbase_position: [0, 0, 0.8]\n"
                                                                       "collisions: environment\n"
                                                                       "torque_limits: {torso_pitch: 35}\n");
  const Finished run = run_wbtune({"import-urdf", description, "--out", (dir / "robot.xml").string()}, dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("floating base"));
  std::array<char, 1000> error{};
  mjModel* m = mj_loadXML((dir / "robot.xml").c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  ASSERT_NE(m, nullptr) << error.data();
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_DOUBLE_EQ(m->qpos0[2], 0.8);
  const int torso = mj_name2id(m, mjOBJ_ACTUATOR, "torso_pitch");
  ASSERT_GE(torso, 0);
  EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * torso + 1], 35.0);  // the description's, not 50000
  EXPECT_EQ(m->nu, m->njnt - 1);  // one motor per hinge
  mj_deleteModel(m);
}

TEST(ImportUrdfCli, RefusesAPlaceholderEffortAndAnMjcfModel) {
  const fs::path dir = fresh_dir("import_urdf_bad");
  const std::string placeholder = write(dir / "placeholder.robot.yaml", "model: " + kUrdf + "\nbase: fixed\n");
  const Finished refused = run_wbtune({"import-urdf", placeholder, "--out", (dir / "robot.xml").string()}, dir);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_THAT(refused.err, HasSubstr("torso_pitch"));
  EXPECT_THAT(refused.err, HasSubstr("torque_limits"));
  EXPECT_FALSE(fs::exists(dir / "robot.xml"));
  const std::string mjcf = write(dir / "mjcf.robot.yaml", "model: " + std::string(WBTUNE_SOURCE_DIR) + "/models/strider_fixed.xml\n");
  const Finished not_urdf = run_wbtune({"import-urdf", mjcf, "--out", (dir / "robot.xml").string()}, dir);
  EXPECT_NE(not_urdf.exit_code, 0);
  EXPECT_THAT(not_urdf.err, HasSubstr("not a URDF"));
}

}  // namespace
}  // namespace wbtune::cli::testing
