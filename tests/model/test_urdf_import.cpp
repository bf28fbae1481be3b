// URDF import (model/urdf_import.hpp) on tests/model/data/humanoid_ish.urdf: the generated MJCF
// loads in MuJoCo with the base, motors, frames and collision filtering the description asks
// for, and bad URDFs or descriptions are refused with messages naming what is wrong.
#include "model_test_support.hpp"
#include "wbtune/model/urdf_import.hpp"

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include "../common/mujoco_handles.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace wbtune::model::test {
namespace {

using wbtune::test::DataPtr;
using wbtune::test::ModelPtr;

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using Base = RobotDescription::Base;
using Collisions = RobotDescription::Collisions;

const std::string kUrdf = data_file("humanoid_ish.urdf");
constexpr int kHinges = 5;  // torso_pitch, r_shoulder_pitch, r_elbow, r_hip_pitch, r_knee

// Every hinge has a usable limit: torso_pitch's URDF effort is the placeholder 50000.
RobotDescription description(Base base, const std::string& urdf = kUrdf) {
  RobotDescription d;
  d.model_file = urdf;
  d.base = base;
  d.base_position = Eigen::Vector3d(0.1, -0.2, 0.9);
  d.base_yaw = 0.4;
  d.torque_limits = {{"torso_pitch", 80.0}};
  return d;
}


ModelPtr load_xml(const std::string& file) {
  std::array<char, 1024> message{};
  ModelPtr m(mj_loadXML(file.c_str(), nullptr, message.data(), static_cast<int>(message.size())));
  EXPECT_TRUE(m) << file << ": " << message.data();
  return m;
}

// The MJCF written into this test's scratch folder, loaded.
ModelPtr import(const RobotDescription& d) { return load_xml(write_urdf_as_mjcf(d, scratch_dir().string())); }

std::string error_of(const RobotDescription& d) {
  try {
    (void)urdf_to_mjcf(d);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A copy of the test URDF with `from` replaced by `to`, in the scratch folder.
std::string edited_urdf(const std::string& from, const std::string& to, const std::string& name = "edited.urdf") {
  std::string text = read_text(kUrdf);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return write_file(scratch_dir() / name, text);
}

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {  // URDF: Rz(yaw) Ry(pitch) Rx(roll)
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d origin(const Eigen::Vector3d& xyz, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation;
  t.translation() = xyz;
  return t;
}

Eigen::Isometry3d world_pose(const mjModel* m, const mjData* d, const char* body) {
  const int b = mj_name2id(m, mjOBJ_BODY, body);
  EXPECT_GE(b, 0) << body;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (b < 0) return t;
  t.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
  t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
  return t;
}

TEST(UrdfImport, FloatingBaseAddsAFreeJointFirstAtTheBasePose) {
  const ModelPtr m = import(description(Base::Floating));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nq, 7 + kHinges);
  EXPECT_EQ(m->nv, 6 + kHinges);
  ASSERT_EQ(m->njnt, 1 + kHinges);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_STREQ(mj_id2name(m.get(), mjOBJ_JOINT, 0), "root");
  EXPECT_EQ(m->jnt_bodyid[0], mj_name2id(m.get(), mjOBJ_BODY, "pelvis"));
  for (int j = 1; j < m->njnt; ++j) EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE) << j;
  // The free joint's initial coordinates are the base pose: position, then yaw about z.
  EXPECT_NEAR(m->qpos0[0], 0.1, 1e-12);
  EXPECT_NEAR(m->qpos0[1], -0.2, 1e-12);
  EXPECT_NEAR(m->qpos0[2], 0.9, 1e-12);
  EXPECT_NEAR(m->qpos0[3], std::cos(0.2), 1e-9);
  EXPECT_NEAR(m->qpos0[6], std::sin(0.2), 1e-9);
  EXPECT_NEAR(m->qpos0[4], 0.0, 1e-12);
  EXPECT_NEAR(m->qpos0[5], 0.0, 1e-12);
  // The URDF's inertias all survive: total mass is the sum of the <mass> values.
  EXPECT_NEAR(m->body_subtreemass[0], 5.0 + 8.0 + 1.0 + 0.6 + 3.0 + 2.0, 1e-9);
}

TEST(UrdfImport, FixedBaseHasNoJointAndStandsAtTheBasePose) {
  const ModelPtr m = import(description(Base::Fixed));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nq, kHinges);
  for (int j = 0; j < m->njnt; ++j) EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE) << j;
  const DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const Eigen::Isometry3d pelvis = world_pose(m.get(), d.get(), "pelvis");
  EXPECT_LT((pelvis.translation() - Eigen::Vector3d(0.1, -0.2, 0.9)).norm(), 1e-12);
  EXPECT_LT((pelvis.linear() - rpy(0, 0, 0.4)).norm(), 1e-9);
}

TEST(UrdfImport, AsModelBaseLeavesTheRootAtTheOriginWithoutAJoint) {
  const ModelPtr m = import(description(Base::AsModel));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nq, kHinges);
  const DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  EXPECT_LT(world_pose(m.get(), d.get(), "pelvis").translation().norm(), 1e-12);
}

TEST(UrdfImport, OneMotorPerHingeWithTorqueLimitsOverridingTheUrdfEffort) {
  RobotDescription d = description(Base::Floating);
  d.torque_limits = {{"torso_pitch", 80.0}, {"r_knee", 25.0}};
  const std::string file = write_urdf_as_mjcf(d, scratch_dir().string());
  const ModelPtr m = load_xml(file);
  ASSERT_TRUE(m);
  const std::map<std::string, double> expected{
      {"torso_pitch", 80.0}, {"r_shoulder_pitch", 30.0}, {"r_elbow", 20.0}, {"r_hip_pitch", 60.0}, {"r_knee", 25.0}};
  ASSERT_EQ(m->nu, kHinges);
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = mj_id2name(m.get(), mjOBJ_ACTUATOR, a);
    ASSERT_TRUE(expected.contains(name)) << name;
    const double limit = expected.at(name);
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_STREQ(mj_id2name(m.get(), mjOBJ_JOINT, m->actuator_trnid[2 * a]), name.c_str());
    EXPECT_EQ(m->actuator_gear[6 * a], 1.0);
    EXPECT_TRUE(m->actuator_ctrllimited[a] && m->actuator_forcelimited[a]) << name;
    EXPECT_EQ(m->actuator_ctrlrange[2 * a], -limit) << name;
    EXPECT_EQ(m->actuator_ctrlrange[2 * a + 1], limit) << name;
    EXPECT_EQ(m->actuator_forcerange[2 * a], -limit) << name;
    EXPECT_EQ(m->actuator_forcerange[2 * a + 1], limit) << name;
  }
  // RobotModel reads the same limits from the generated file, and sees the floating base.
  const RobotModel robot = RobotModel::load(file);
  EXPECT_TRUE(robot.floating_base());
  ASSERT_EQ(robot.nu(), kHinges);
  for (int c = 0; c < robot.nu(); ++c) {
    const double limit = expected.at(robot.actuated_joint_names()[static_cast<std::size_t>(c)]);
    EXPECT_EQ(robot.torque_upper()[c], limit);
    EXPECT_EQ(robot.torque_lower()[c], -limit);
  }
}

TEST(UrdfImport, PlaceholderOrMissingEffortsAreRefusedListingEveryJoint) {
  RobotDescription d = description(Base::Floating);
  d.torque_limits.clear();
  EXPECT_THAT(error_of(d), AllOf(HasSubstr(kUrdf), HasSubstr("'torso_pitch' (effort \"50000\")"),
                                 HasSubstr("torque_limits:"), Not(HasSubstr("r_knee"))));
  // A second bad joint (no effort at all) is listed with the first.
  d.model_file = edited_urdf("effort=\"20\" ", "");
  EXPECT_THAT(error_of(d), AllOf(HasSubstr("2 joint(s)"), HasSubstr("'torso_pitch' (effort \"50000\")"),
                                 HasSubstr("'r_elbow' (effort missing)")));
  // A torque_limits entry makes the placeholder harmless.
  d.model_file = kUrdf;
  d.torque_limits = {{"torso_pitch", 80.0}};
  EXPECT_NO_THROW((void)urdf_to_mjcf(d));
}

TEST(UrdfImport, TorqueLimitsNamingNoJointGetTheNearestNames) {
  RobotDescription d = description(Base::Floating);
  d.file = "/somewhere/humanoid.robot.yaml";
  d.torque_limits.emplace_back("r_kne", 10.0);
  EXPECT_THAT(error_of(d), AllOf(HasSubstr(kUrdf), HasSubstr("/somewhere/humanoid.robot.yaml"),
                                 HasSubstr("'r_kne'"), HasSubstr("'r_knee'")));
  d.torque_limits.back() = {"r_hand_fixed", 10.0};  // a fixed joint has no motor
  EXPECT_THAT(error_of(d), HasSubstr("'r_hand_fixed' is not a revolute"));
  d.torque_limits.back() = {"r_knee", -3.0};
  EXPECT_THAT(error_of(d), AllOf(HasSubstr("torque_limits.r_knee = -3"), HasSubstr("> 0")));
}

// Fixed-joint frames stay bodies (fusestatic off), where the URDF's origins put them.
TEST(UrdfImport, FixedJointFramesSurviveAtTheComposedUrdfOrigins) {
  const ModelPtr m = import(description(Base::Floating));
  ASSERT_TRUE(m);
  const DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());  // qpos0: the base pose, every hinge at 0
  const Eigen::Isometry3d base = origin(Eigen::Vector3d(0.1, -0.2, 0.9), rpy(0, 0, 0.4));
  const Eigen::Isometry3d hand = base * origin({0, 0, 0.1}) * origin({0, -0.15, 0.28}, rpy(0.2, 0, 0)) *
                                 origin({0, 0, -0.2}, rpy(0, 0.3, 0)) * origin({0.02, 0, -0.2}, rpy(0, 0, 0.5));
  const Eigen::Isometry3d sole =
      base * origin({0, -0.1, -0.05}) * origin({0, 0, -0.3}) * origin({0.03, 0, -0.32}, rpy(0.1, -0.2, 0));
  for (const auto& [name, expected] : {std::pair{"r_hand", hand}, std::pair{"r_sole", sole}}) {
    const Eigen::Isometry3d actual = world_pose(m.get(), d.get(), name);
    EXPECT_LT((actual.translation() - expected.translation()).norm(), 1e-12) << name;
    EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-12) << name;
  }
  // And RobotModel finds them as frames of the generated model.
  const RobotModel robot = RobotModel::load(write_urdf_as_mjcf(description(Base::Floating), scratch_dir().string()));
  EXPECT_EQ(robot.frame("r_hand").kind, FrameKind::Body);
  EXPECT_EQ(robot.frame("r_sole").kind, FrameKind::Body);
}

struct ContactCounts {
  int self = 0, floor = 0;
};

// The robot with its knee folded into the pelvis box and its leg touching a floor plane, in a
// scene that includes the generated MJCF (collision filtering must hold in a real scene).
ContactCounts contacts_with_folded_knee(Collisions collisions) {
  RobotDescription d = description(Base::Fixed);
  d.base_position = Eigen::Vector3d(0, 0, 0.34);  // the knee, 0.35 m below the pelvis, 1 cm under the floor
  d.base_yaw = 0.0;
  d.collisions = collisions;
  const std::filesystem::path dir = scratch_dir();
  const std::string robot = write_urdf_as_mjcf(d, dir.string());
  const std::string scene = write_file(dir / "scene.xml", "<mujoco><include file=\"" + std::filesystem::path(robot).filename().string() +
                                                              "\"/><worldbody><geom name=\"floor\" type=\"plane\" "
                                                              "size=\"2 2 0.1\"/></worldbody></mujoco>");
  const ModelPtr m = load_xml(scene);
  if (!m) return {-1, -1};
  const DataPtr data(mj_makeData(m.get()));
  data->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "r_knee")]] = -3.0;
  mj_forward(m.get(), data.get());
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, "floor");
  ContactCounts counts;
  for (int c = 0; c < data->ncon; ++c) {
    const mjContact& contact = data->contact[c];
    (contact.geom1 == floor || contact.geom2 == floor ? counts.floor : counts.self) += 1;
  }
  // The visual sphere on the torso never touches anything, in either mode.
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_group[g] == 1) {
      EXPECT_TRUE(m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) << g;
    }
  return counts;
}

TEST(UrdfImport, EnvironmentOnlyCollisionsDropSelfContactsAndKeepTheFloor) {
  const ContactCounts as_model = contacts_with_folded_knee(Collisions::AsModel);
  EXPECT_GT(as_model.self, 0) << "the folded shank should overlap the pelvis box";
  EXPECT_GT(as_model.floor, 0);
  const ContactCounts environment_only = contacts_with_folded_knee(Collisions::EnvironmentOnly);
  EXPECT_EQ(environment_only.self, 0);
  EXPECT_GT(environment_only.floor, 0);
}

// A binary STL tetrahedron (outward faces), for the mesh-path tests.
void write_tetrahedron_stl(const std::filesystem::path& file) {
  const std::array<std::array<float, 3>, 4> v{{{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, 0, 0.1f}}};
  const std::array<std::array<int, 3>, 4> faces{{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  std::ofstream out(file, std::ios::binary);
  const std::array<char, 80> header{};
  out.write(header.data(), header.size());
  const std::uint32_t count = faces.size();
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (const auto& f : faces) {
    const std::array<float, 3> normal{0, 0, 0};  // MuJoCo recomputes normals
    out.write(reinterpret_cast<const char*>(normal.data()), sizeof normal);
    for (int i : f) out.write(reinterpret_cast<const char*>(v[static_cast<std::size_t>(i)].data()), sizeof v[0]);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), sizeof attributes);
  }
}

// package://PKG/meshes/simmechanics/F with F in <package root>/meshes: iCub's layout.
TEST(UrdfImport, PackageMeshPathsAreFoundAndWrittenAbsolute) {
  const std::filesystem::path dir = scratch_dir();
  std::filesystem::create_directories(dir / "pkg" / "urdf");
  std::filesystem::create_directories(dir / "pkg" / "meshes");
  write_tetrahedron_stl(dir / "pkg" / "meshes" / "tetra.stl");
  std::string text = read_text(kUrdf);
  const std::string box = "<collision><geometry><box size=\"0.2 0.3 0.2\"/></geometry></collision>";
  const std::string mesh = "<geometry><mesh filename=\"package://pkg/meshes/simmechanics/tetra.stl\"/></geometry>";
  text.replace(text.find(box), box.size(), box + "<visual>" + mesh + "</visual><collision>" + mesh + "</collision>");
  RobotDescription d = description(Base::Floating, write_file(dir / "pkg" / "urdf" / "robot.urdf", text));
  const std::string mjcf = write_urdf_as_mjcf(d, (dir / "out").string());
  EXPECT_THAT(read_text(mjcf), HasSubstr("file=\"" + (dir / "pkg" / "meshes" / "tetra.stl").string() + "\""));
  const ModelPtr m = load_xml(mjcf);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nmesh, 1);
  // The collision mesh collides, the visual copy does not.
  int colliding = 0, visual = 0;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_type[g] == mjGEOM_MESH) (m->geom_contype[g] ? colliding : visual) += 1;
  EXPECT_EQ(colliding, 1);
  EXPECT_EQ(visual, 1);

  // A relative name is looked up under the URDF's own <mujoco><compiler meshdir>, as MuJoCo would.
  std::string relative = text;
  const std::string robot = "<robot name=\"humanoid_ish\">";
  relative.replace(relative.find(robot), robot.size(), robot + "<mujoco><compiler meshdir=\"../meshes\"/></mujoco>");
  for (std::size_t at; (at = relative.find("package://pkg/meshes/simmechanics/")) != std::string::npos;)
    relative.erase(at, std::strlen("package://pkg/meshes/simmechanics/"));
  RobotDescription with_meshdir = d;
  with_meshdir.model_file = write_file(dir / "pkg" / "urdf" / "meshdir.urdf", relative);
  EXPECT_TRUE(load_xml(write_urdf_as_mjcf(with_meshdir, (dir / "out").string())));

  // The same URDF with the mesh gone names the file, the line and where it looked.
  std::filesystem::remove(dir / "pkg" / "meshes" / "tetra.stl");
  EXPECT_THAT(error_of(d), AllOf(HasSubstr("robot.urdf"), HasSubstr("mesh 'package://pkg/meshes/simmechanics/tetra.stl'"),
                                 HasSubstr("line "), HasSubstr("not found"),
                                 HasSubstr("'" + (dir / "pkg").string() + "'")));
}

struct BadUrdf {
  std::string from, to;
  std::vector<std::string> expected;
};

TEST(UrdfImport, BadUrdfsAreRefusedNamingTheElementAndValue) {
  const std::vector<BadUrdf> cases{
      {"<joint name=\"r_knee\" type=\"revolute\">", "<joint name=\"r_knee\" type=\"planar\">",
       {"joint 'r_knee'", "type 'planar'", "line "}},
      {"<joint name=\"r_knee\" type=\"revolute\">", "<joint name=\"r_knee\" type=\"floating\">",
       {"joint 'r_knee'", "'floating'"}},
      {"<joint name=\"r_knee\" type=\"revolute\">", "<joint name=\"r_knee\" type=\"hinge\">",
       {"joint 'r_knee'", "type 'hinge'", "expected revolute"}},
      {"<link name=\"r_hand\"/>", "<link/>", {"<link> at line", "has no name"}},
      {"<child link=\"r_shank\"/>", "<child link=\"r_shin\"/>", {"joint 'r_knee'", "'r_shin'", "'r_shank'"}},
      {"<robot name=\"humanoid_ish\">", "<robt name=\"humanoid_ish\">", {"not readable XML"}},
      {"<link name=\"r_sole\"/>", "<link name=\"r_sole\"/><link name=\"stray\"/>", {"2 root links", "'stray'"}},
  };
  for (const BadUrdf& bad : cases) {
    SCOPED_TRACE(bad.to);
    const std::string message = error_of(description(Base::Floating, edited_urdf(bad.from, bad.to)));
    EXPECT_THAT(message, HasSubstr("edited.urdf"));
    for (const std::string& part : bad.expected) EXPECT_THAT(message, HasSubstr(part));
  }
  EXPECT_THAT(error_of(description(Base::Floating, "/no/such/robot.urdf")),
              AllOf(HasSubstr("/no/such/robot.urdf"), HasSubstr("does not exist")));
}

}  // namespace
}  // namespace wbtune::model::test
