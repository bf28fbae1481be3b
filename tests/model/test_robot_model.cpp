// Loading robot models and descriptions: structure (floating base, actuation, limits), frame and
// joint lookup, and the errors a user gets for bad files and bad names.
#include "model_test_support.hpp"

#include "wbtune/model/name_suggestions.hpp"
#include "wbtune/model/robot_description.hpp"
#include "wbtune/model/robot_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <limits>
#include <set>

namespace wbtune::model::test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The message of the Error thrown by `f` (fails the test when nothing or something else is thrown).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected wbtune::Error, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected wbtune::Error, nothing was thrown";
  return {};
}

TEST(RobotModel, FixedArmStructureActuationAndLimits) {
  const RobotModel model = RobotModel::load(data_file("arm7.xml"));
  EXPECT_FALSE(model.floating_base());
  EXPECT_EQ(model.base_dofs(), 0);
  EXPECT_EQ(model.nq(), 7);
  EXPECT_EQ(model.nv(), 7);
  EXPECT_EQ(model.nu(), 7);
  EXPECT_TRUE(model.mj()->opt.disableflags & mjDSBL_CONTACT);
  EXPECT_EQ(model.description().root_frame, "base");
  EXPECT_TRUE(std::filesystem::path(model.description().model_file).is_absolute());
  EXPECT_EQ(model.actuated_joint_names(), (std::vector<std::string>{"j1", "j2", "j3", "j4", "j5", "j6", "j7"}));
  EXPECT_EQ(model.actuation_selection(), Eigen::MatrixXd::Identity(7, 7));
  // m1: gear 2, forcerange [-20, 30]; m2: ctrl-limited motor, gear 40; m5: unlimited;
  // m6: gear -3 flips forcerange [-1, 2] to [-6, 3].
  EXPECT_DOUBLE_EQ(model.torque_lower()[0], -40.0);
  EXPECT_DOUBLE_EQ(model.torque_upper()[0], 60.0);
  EXPECT_DOUBLE_EQ(model.torque_lower()[1], -40.0);
  EXPECT_DOUBLE_EQ(model.torque_upper()[1], 40.0);
  EXPECT_DOUBLE_EQ(model.torque_lower()[2], -15.0);
  EXPECT_EQ(model.torque_lower()[4], -kInf);
  EXPECT_EQ(model.torque_upper()[4], kInf);
  EXPECT_DOUBLE_EQ(model.torque_lower()[5], -6.0);
  EXPECT_DOUBLE_EQ(model.torque_upper()[5], 3.0);
  EXPECT_DOUBLE_EQ(model.position_lower()[3], -2.0);
  EXPECT_DOUBLE_EQ(model.position_upper()[3], 0.5);
  EXPECT_EQ(model.position_lower()[4], -kInf);  // j5 has no range
  EXPECT_EQ(model.position_upper()[4], kInf);
  EXPECT_TRUE((model.velocity_limit().array() == kInf).all());
  Eigen::VectorXd home(7);
  home << 0.1, 0.3, -0.2, -1.0, 0.4, 0.2, -0.1;
  EXPECT_EQ(model.keyframe_qpos("home"), home);
  EXPECT_EQ(model.keyframe_qpos(), Eigen::VectorXd::Zero(7));
}

TEST(RobotModel, FloatingChainStructure) {
  const RobotModel model = RobotModel::load(data_file("floating_chain.xml"));
  EXPECT_TRUE(model.floating_base());
  EXPECT_EQ(model.base_dofs(), 6);
  EXPECT_EQ(model.nq(), 20);
  EXPECT_EQ(model.nv(), 18);
  EXPECT_EQ(model.nu(), 8);
  EXPECT_EQ(model.description().root_frame, "pelvis");
  // A bare model gets no frame roles, whatever its frames are called (this one has r_hand,
  // l_sole and torso): roles come from a robot description only.
  EXPECT_EQ(model.description().right_hand_frame, "");
  EXPECT_EQ(model.description().left_sole_frame, "");
  EXPECT_EQ(model.description().torso_frame, "");
  EXPECT_TRUE(model.description().file.empty());
  // free (6) + ball (3) come first: r_shoulder is dof 9 and qpos 11 (7 + 4).
  EXPECT_EQ(model.joint_dof("r_shoulder"), 9);
  EXPECT_EQ(model.joint_qpos("r_shoulder"), 11);
  EXPECT_EQ(model.joint_dof("r_slide"), 11);
  EXPECT_DOUBLE_EQ(model.position_lower()[11], -0.05);
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(model.position_lower()[k], -kInf) << k;
    EXPECT_EQ(model.actuation_selection().row(k).norm(), 0.0) << k;
  }
  EXPECT_EQ(model.actuation_selection().sum(), 8.0);
  EXPECT_EQ(model.actuation_selection()(model.joint_dof("l_knee"), 6), 1.0);
  EXPECT_EQ(model.actuated_dofs()[6], model.joint_dof("l_knee"));
  EXPECT_EQ(model.keyframe_qpos("stand")[2], 0.86);
  EXPECT_THAT(error_of([&] { (void)model.joint_dof("waist"); }), HasSubstr("free or ball"));
}

TEST(RobotModel, TinyUrdfLoads) {
  const RobotModel model = RobotModel::load(data_file("tiny.urdf"));
  EXPECT_FALSE(model.floating_base());
  EXPECT_EQ(model.nv(), 2);
  EXPECT_EQ(model.nu(), 0);  // URDF carries no actuators
  EXPECT_EQ(model.frame("tool").kind, FrameKind::Body);
  EXPECT_DOUBLE_EQ(model.position_lower()[model.joint_dof("elbow")], -2.0);
  EXPECT_TRUE(model.mj()->opt.disableflags & mjDSBL_CONTACT);
}

// The shipped lists are never empty, every complete model loads in MuJoCo without a message,
// there is a fixed-base and a floating-base robot, and every robot file a shipped scenario names
// is one of them: a model that is renamed or removed fails here instead of being skipped.
TEST(ShippedModels, AreListedLoadAndCoverEveryFileTheScenariosName) {
  const std::vector<std::string> complete = wbtune::test::shipped_mjcf_models();
  const std::vector<std::string> robots = shipped_robot_models();
  ASSERT_FALSE(complete.empty()) << "no complete MJCF model under " << wbtune::test::shipped_model_dir();
  int fixed = 0, floating = 0;
  for (const std::string& file : complete) {
    char error[1000] = "";
    mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
    EXPECT_NE(m, nullptr) << file << ": " << error;
    EXPECT_STREQ(error, "") << file;
    if (!m) continue;
    int free_joints = 0;
    for (int j = 0; j < m->njnt; ++j) free_joints += m->jnt_type[j] == mjJNT_FREE;
    EXPECT_EQ(declared_free_joints(file), free_joints) << file << ": the text scan that sorts robots from scenes";
    mj_deleteModel(m);
  }
  for (const std::string& file : robots) {
    const RobotModel model = load_model_or_description(file);
    (model.floating_base() ? floating : fixed) += 1;
  }
  EXPECT_GE(fixed, 1);
  EXPECT_GE(floating, 1);
  // The iCub models the scenarios are built on are among those the parameterised model tests run on.
  for (const char* name : {"icub_fixed.xml", "icub_floating.xml"})
    EXPECT_NE(std::find(robots.begin(), robots.end(), repo_model(name)), robots.end())
        << name << " is not in the discovered robot models under " << wbtune::test::shipped_model_dir();
  // No model file falls outside the discovery rules (tests/common/shipped_models.hpp): a new one
  // must be a complete model, an included fragment or a *.robot.yaml to be tested at all.
  for (const std::string& file : wbtune::test::unclassified_model_files())
    ADD_FAILURE() << file << ": neither a complete model (<mujoco model=\"...\">), nor included by a model under "
                  << wbtune::test::shipped_model_dir() << ", nor a robot description (*.robot.yaml)";

  std::set<std::filesystem::path> shipped;
  for (const auto& list : {complete, wbtune::test::shipped_urdf_models(), wbtune::test::shipped_descriptions()})
    for (const std::string& file : list) shipped.insert(std::filesystem::weakly_canonical(file));
  int named = 0;
  const std::filesystem::path scenario_dir = std::filesystem::path(WBTUNE_SOURCE_DIR) / "scenarios";
  for (const auto& entry : std::filesystem::directory_iterator(scenario_dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const YAML::Node robot = YAML::LoadFile(entry.path().string())["robot"];
    for (const char* key : {"model", "scene", "description"}) {
      if (!robot || !robot[key]) continue;
      const std::filesystem::path file = std::filesystem::weakly_canonical(scenario_dir / robot[key].as<std::string>());
      EXPECT_TRUE(shipped.count(file)) << entry.path() << ": robot." << key << " = " << file
                                       << " is not a shipped model under " << wbtune::test::shipped_model_dir();
      ++named;
    }
  }
  EXPECT_GE(named, 2) << "the shipped scenarios name no robot file";
}

// The discovery rules on a folder made for them: a complete MJCF (named), its include fragment
// (also in a subfolder), a URDF and a description are listed; an .xml nobody includes that names
// no model and a .yaml that is not a *.robot.yaml are reported, not silently dropped.
TEST(ShippedModels, DiscoveryListsModelsAndReportsFilesItWouldMiss) {
  const auto dir = scratch_dir();
  std::filesystem::create_directories(dir / "parts");
  write_file(dir / "robot.xml", "<mujoco model=\"robot\">\n  <include file=\"parts/body.xml\"/>\n</mujoco>\n");
  write_file(dir / "parts" / "body.xml", "<mujoco>\n  <include file=\"../actuators.xml\"/>\n</mujoco>\n");
  write_file(dir / "actuators.xml", "<mujoco>\n</mujoco>\n");
  write_file(dir / "orphan.xml", "<mujoco>\n  <worldbody/>\n</mujoco>\n");
  write_file(dir / "arm.urdf", "<robot name=\"arm\"/>\n");
  write_file(dir / "arm.robot.yaml", "model: arm.urdf\nroot: base\n");
  write_file(dir / "arm.yaml", "model: arm.urdf\nroot: base\n");
  const auto in = [&](const char* name) { return (dir / name).string(); };
  EXPECT_EQ(wbtune::test::shipped_mjcf_models(dir), std::vector<std::string>{in("robot.xml")});
  EXPECT_EQ(wbtune::test::shipped_urdf_models(dir), std::vector<std::string>{in("arm.urdf")});
  EXPECT_EQ(wbtune::test::shipped_descriptions(dir), std::vector<std::string>{in("arm.robot.yaml")});
  EXPECT_EQ(wbtune::test::unclassified_model_files(dir), (std::vector<std::string>{in("arm.yaml"), in("orphan.xml")}));
}

TEST(RobotModel, ProjectIcubModels) {
  const RobotModel fixed = RobotModel::load_description(repo_model("icub_fixed.robot.yaml"));
  EXPECT_FALSE(fixed.floating_base());
  EXPECT_EQ(fixed.nv(), 32);
  EXPECT_EQ(fixed.nu(), 32);
  EXPECT_EQ(fixed.actuation_selection(), Eigen::MatrixXd::Identity(32, 32));
  EXPECT_EQ(fixed.description().root_frame, "root_link");
  EXPECT_EQ(fixed.description().right_hand_frame, "r_hand");
  EXPECT_EQ(fixed.description().torso_frame, "torso");
  EXPECT_EQ(fixed.keyframe_qpos("home").size(), 32);

  const RobotModel floating = RobotModel::load_description(data_file("icub_floating.robot.yaml"));
  EXPECT_TRUE(floating.floating_base());
  EXPECT_EQ(floating.nq(), 39);
  EXPECT_EQ(floating.nv(), 38);
  EXPECT_EQ(floating.nu(), 32);
  EXPECT_EQ(floating.actuation_selection().topRows(6).norm(), 0.0);
  EXPECT_EQ(floating.actuation_selection().bottomRows(32), Eigen::MatrixXd::Identity(32, 32));
  EXPECT_TRUE(floating.torque_upper().allFinite());
  EXPECT_TRUE((floating.torque_lower().array() < 0).all() && (floating.torque_upper().array() > 0).all());
  EXPECT_EQ(floating.frame("l_sole").kind, FrameKind::Site);
  EXPECT_TRUE(floating.mj()->opt.disableflags & mjDSBL_CONTACT);
  EXPECT_EQ(floating.keyframe_qpos("stand").size(), 39);
}

TEST(RobotModel, FrameLookupFindsBodiesAndSites) {
  const RobotModel model = RobotModel::load(data_file("arm7.xml"));
  const Frame body = model.frame("link4");
  EXPECT_EQ(body.kind, FrameKind::Body);
  EXPECT_EQ(body.id, mj_name2id(model.mj(), mjOBJ_BODY, "link4"));
  EXPECT_EQ(body.body_id, body.id);
  const Frame site = model.frame("tool_tip");
  EXPECT_EQ(site.kind, FrameKind::Site);
  EXPECT_EQ(site.id, 0);
  EXPECT_EQ(site.body_id, mj_name2id(model.mj(), mjOBJ_BODY, "tool"));
  EXPECT_EQ(site.name, "tool_tip");
}

TEST(RobotModel, UnknownNamesListNearestNames) {
  const RobotModel model = RobotModel::load(data_file("arm7.xml"));
  const std::string frame_error = error_of([&] { (void)model.frame("tool_tp"); });
  EXPECT_THAT(frame_error, AllOf(HasSubstr("'tool_tp'"), HasSubstr("arm7.xml"), HasSubstr("'tool_tip'"),
                                 HasSubstr("'tool'")));
  // Only the nearest 5 of the 11 frames: 5 quoted names after "nearest names:".
  const std::string listed = frame_error.substr(frame_error.find("nearest names:"));
  EXPECT_EQ(std::count(listed.begin(), listed.end(), '\''), 10) << listed;
  EXPECT_THAT(error_of([&] { (void)model.joint_dof("j8"); }), AllOf(HasSubstr("'j8'"), HasSubstr("'j1'")));
  EXPECT_THAT(error_of([&] { (void)model.keyframe_qpos("hom"); }), AllOf(HasSubstr("'hom'"), HasSubstr("'home'")));
}

TEST(RobotModel, SetStateRejectsWrongSizesAndNonFiniteValues) {
  const RobotModel model = RobotModel::load(data_file("arm7.xml"));
  RobotData data(model);
  EXPECT_THAT(error_of([&] { set_state(model, data, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(7)); }),
              AllOf(HasSubstr("size 7"), HasSubstr("got 6")));
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(7);
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(error_of([&] { set_state(model, data, Eigen::VectorXd::Zero(7), bad); }), HasSubstr("NaN"));
}

TEST(RobotModelErrors, MissingMalformedAndMeshlessFiles) {
  EXPECT_THAT(error_of([] { (void)RobotModel::load(data_file("no_such_model.xml")); }),
              AllOf(HasSubstr("no_such_model.xml"), HasSubstr("does not exist")));
  EXPECT_THAT(error_of([] { (void)RobotModel::load(data_file("malformed.xml")); }),
              AllOf(HasSubstr("malformed.xml"), HasSubstr("MuJoCo says"), HasSubstr("XML")));
  EXPECT_THAT(error_of([] { (void)RobotModel::load(data_file("tiny_missing_mesh.urdf")); }),
              AllOf(HasSubstr("tiny_missing_mesh.urdf"), HasSubstr("no_such_mesh")));
}

TEST(RobotModelErrors, UnsupportedModelStructures) {
  const auto dir = scratch_dir();
  const std::string two_free = write_file(dir / "two_free.xml", R"(
<mujoco><worldbody>
  <body name="robot"><freejoint/><geom size="0.1"/></body>
  <body name="ball"><freejoint name="ball_free"/><geom size="0.1"/></body>
</worldbody></mujoco>)");
  EXPECT_THAT(error_of([&] { (void)RobotModel::load(two_free); }),
              AllOf(HasSubstr("two_free.xml"), HasSubstr("'ball_free'"), HasSubstr("'ball'")));
  const std::string site_actuator = write_file(dir / "site_actuator.xml", R"(
<mujoco><worldbody>
  <body name="link"><joint name="hinge"/><geom size="0.1"/><site name="tip"/></body>
</worldbody><actuator><general name="thruster" site="tip"/></actuator></mujoco>)");
  EXPECT_THAT(error_of([&] { (void)RobotModel::load(site_actuator); }),
              AllOf(HasSubstr("'thruster'"), HasSubstr("joint")));
  const std::string double_drive = write_file(dir / "double_drive.xml", R"(
<mujoco><worldbody>
  <body name="link"><joint name="hinge"/><geom size="0.1"/></body>
</worldbody><actuator><motor name="a" joint="hinge"/><motor name="b" joint="hinge"/></actuator></mujoco>)");
  EXPECT_THAT(error_of([&] { (void)RobotModel::load(double_drive); }),
              AllOf(HasSubstr("'hinge'"), HasSubstr("'a'"), HasSubstr("'b'")));
}

TEST(RobotDescription, LoadsFramesActuatorMapAndVelocityLimits) {
  const RobotModel model = RobotModel::load_description(data_file("arm7.robot.yaml"));
  EXPECT_EQ(model.description().model_file, data_file("arm7.xml"));
  EXPECT_EQ(model.description().root_frame, "base");
  EXPECT_EQ(model.description().right_hand_frame, "tool_tip");
  EXPECT_EQ(model.description().left_hand_frame, "");  // not given, no default from a YAML
  EXPECT_EQ(model.nu(), 4);
  EXPECT_EQ(model.actuated_joint_names(), (std::vector<std::string>{"j1", "j2", "j4", "j6"}));
  EXPECT_EQ(model.actuation_selection()(3, 2), 1.0);
  EXPECT_EQ(model.actuation_selection().sum(), 4.0);
  EXPECT_DOUBLE_EQ(model.torque_lower()[3], -6.0);  // m6
  EXPECT_DOUBLE_EQ(model.velocity_limit()[0], 2.5);
  EXPECT_DOUBLE_EQ(model.velocity_limit()[3], 1.5);
  EXPECT_EQ(model.velocity_limit()[1], kInf);

  const RobotModel floating = RobotModel::load_description(data_file("floating_chain.robot.yaml"));
  EXPECT_TRUE(floating.floating_base());
  EXPECT_EQ(floating.description().right_sole_frame, "r_sole");
  EXPECT_EQ(floating.nu(), 8);

  const RobotModel urdf = RobotModel::load_description(data_file("tiny.robot.yaml"));
  EXPECT_EQ(urdf.description().right_hand_frame, "tool");
  EXPECT_DOUBLE_EQ(urdf.velocity_limit()[urdf.joint_dof("elbow")], 3.0);
}

struct BadDescription {
  std::string label;
  std::string yaml;
  std::vector<std::string> expected_fragments;
};

std::ostream& operator<<(std::ostream& os, const BadDescription& c) { return os << c.label; }

class BadDescriptions : public ::testing::TestWithParam<BadDescription> {};

TEST_P(BadDescriptions, ErrorNamesFileKeyAndValue) {
  const auto dir = scratch_dir();
  std::string yaml = GetParam().yaml;
  const std::string arm = data_file("arm7.xml");
  for (std::size_t at = yaml.find("@ARM@"); at != std::string::npos; at = yaml.find("@ARM@"))
    yaml.replace(at, 5, arm);
  const std::string file = write_file(dir / "bad.robot.yaml", yaml);
  const std::string message = error_of([&] { (void)RobotModel::load_description(file); });
  EXPECT_THAT(message, HasSubstr("bad.robot.yaml"));
  for (const std::string& fragment : GetParam().expected_fragments) EXPECT_THAT(message, HasSubstr(fragment));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadDescriptions,
    ::testing::Values(
        BadDescription{"unknown_key", "model: @ARM@\nroot: base\nrobot_name: arm\n", {"'robot_name'", ":3"}},
        BadDescription{"unknown_frame_key", "model: @ARM@\nroot: base\nframes:\n  head: link7\n", {"frames.head", "unknown key 'head'", "pelvis"}},
        BadDescription{"missing_model", "root: base\n", {"'model'", "missing"}},
        BadDescription{"model_not_text", "model: [a, b]\nroot: base\n", {"model", "a list"}},
        BadDescription{"frames_not_a_map", "model: @ARM@\nroot: base\nframes: [a, b]\n", {"frames", "expected a mapping", "a list"}},
        BadDescription{"name_not_a_scalar", "model: @ARM@\nroot: {a: 1}\n", {"root", "a mapping"}},
        BadDescription{"not_yaml", "model: [unclosed\n", {"malformed YAML"}},
        BadDescription{"not_a_map", "- model\n- root\n", {"expected a mapping", "a list"}},
        BadDescription{"model_file_missing", "model: nowhere/arm.xml\nroot: base\n", {"nowhere/arm.xml", "does not exist"}},
        BadDescription{"absent_frame", "model: @ARM@\nroot: base\nframes:\n  right_hand: tool_tp\n",
                       {"frames.right_hand", "'tool_tp'", "'tool_tip'"}},
        BadDescription{"absent_root", "model: @ARM@\nroot: bse\n", {"root", "'bse'", "'base'"}},
        BadDescription{"absent_joint", "model: @ARM@\nroot: base\njoint_actuators:\n  j9: m1\n",
                       {"joint_actuators", "'j9'", "'j1'"}},
        BadDescription{"absent_actuator", "model: @ARM@\nroot: base\njoint_actuators:\n  j1: motor1\n",
                       {"joint_actuators.j1", "'motor1'", "'m1'"}},
        BadDescription{"actuator_on_other_joint", "model: @ARM@\nroot: base\njoint_actuators:\n  j1: m2\n",
                       {"joint_actuators.j1", "'m2'", "does not drive"}},
        BadDescription{"negative_velocity_limit", "model: @ARM@\nroot: base\nvelocity_limits:\n  j1: -2\n",
                       {"velocity_limits.j1", "-2", "positive"}},
        BadDescription{"text_velocity_limit", "model: @ARM@\nroot: base\nvelocity_limits:\n  j1: fast\n",
                       {"velocity_limits.j1", "'fast'"}},
        BadDescription{"velocity_limit_unknown_joint", "model: @ARM@\nroot: base\nvelocity_limits:\n  jj1: 2\n",
                       {"velocity_limits.jj1", "'jj1'", "'j1'"}}),
    [](const ::testing::TestParamInfo<BadDescription>& info) { return info.param.label; });

TEST(RobotDescription, MissingYamlFile) {
  EXPECT_THAT(error_of([] { (void)RobotModel::load_description(data_file("nothing.robot.yaml")); }),
              AllOf(HasSubstr("nothing.robot.yaml"), HasSubstr("No such file")));
}

TEST(NameSuggestions, EditDistanceAndRanking) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("R_Hand", "r_hand"), 0u);  // case-insensitive
  EXPECT_EQ(edit_distance("r_sole", "l_sole"), 1u);
  const std::vector<std::string> names{"l_hand", "r_hand", "r_sole", "chest", "root_link", "head"};
  EXPECT_EQ(nearest_names("r_hnd", names, 3), (std::vector<std::string>{"r_hand", "l_hand", "r_sole"}));
  EXPECT_EQ(nearest_names("x", {}, 3).size(), 0u);
  EXPECT_EQ(format_nearest_names("chst", names, 1), "'chest'");
  EXPECT_EQ(format_nearest_names("chst", {}, 1), "(none)");
}

}  // namespace
}  // namespace wbtune::model::test
