// Checks the iCub MJCF models under models/ against the iCubGazeboV2_5 URDF numbers (joint names,
// ranges, tree, masses, zero-pose geometry) and against physical outcomes (standing on the floor,
// holding a pose, touching the obstacle, carrying the payload). Raw MuJoCo C API on purpose: the
// models must be right independently of wbtune's own model layer.
#include "../common/shipped_models.hpp"

#include "model_file_checks.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace wbtune::test;
// Every complete model under models/ (listed, not named here), as paths below kModelDir.
std::vector<std::string> all_model_files() {
  std::vector<std::string> files;
  for (const std::string& file : wbtune::test::shipped_mjcf_models())
    files.push_back(std::filesystem::relative(file, wbtune::test::shipped_model_dir()).string());
  return files;
}


// MuJoCo reports runtime warnings through this hook as well as through mjData.warning.
int g_warning_messages = 0;
std::string g_last_warning;
void count_warning(const char* message) {
  ++g_warning_messages;
  g_last_warning = message;
}

ModelPtr load(const std::string& file) {
  mju_user_warning = count_warning;
  return load_model_file(file);
}






Eigen::Matrix3d quat_to_matrix(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

// ---- reference data: icub-v2_5-facts.md (URDF values) --------------------------------------
struct JointFact {
  const char* name;
  double lower, upper;  // rad
  double effort;        // realistic torque limit, N.m (section 5)
};
const std::vector<JointFact> kJoints = {
    {"torso_pitch", -0.3491, 1.2217, 36},       {"torso_roll", -0.5236, 0.5236, 80},
    {"torso_yaw", -0.8727, 0.8727, 80},         {"neck_pitch", -0.6981, 0.384, 20},
    {"neck_roll", -0.3491, 0.3491, 20},         {"neck_yaw", -0.8727, 0.8727, 20},
    {"r_shoulder_pitch", -1.6668, 0.1745, 84},  {"r_shoulder_roll", 0, 2.8065, 84},
    {"r_shoulder_yaw", -0.6458, 1.3963, 34},    {"r_elbow", 0.2618, 1.85, 20},
    {"r_wrist_prosup", -1.0472, 1.0472, 0.45},  {"r_wrist_pitch", -1.3963, 0.4363, 0.65},
    {"r_wrist_yaw", -0.3491, 0.4363, 0.65},     {"l_shoulder_pitch", -1.6668, 0.1745, 84},
    {"l_shoulder_roll", 0, 2.8065, 84},         {"l_shoulder_yaw", -0.6458, 1.3963, 34},
    {"l_elbow", 0.2618, 1.85, 20},              {"l_wrist_prosup", -1.0472, 1.0472, 0.45},
    {"l_wrist_pitch", -1.3963, 0.4363, 0.65},   {"l_wrist_yaw", -0.3491, 0.4363, 0.65},
    {"r_hip_pitch", -0.7854, 2.3387, 55.5},     {"r_hip_roll", -0.3491, 2.0944, 37},
    {"r_hip_yaw", -1.3963, 1.3963, 37},         {"r_knee", -2.1642, 0.0698, 37},
    {"r_ankle_pitch", -0.6109, 0.6109, 37},     {"r_ankle_roll", -0.4363, 0.4363, 37},
    {"l_hip_pitch", -0.7854, 2.3387, 55.5},     {"l_hip_roll", -0.3491, 2.0944, 37},
    {"l_hip_yaw", -1.3963, 1.3963, 37},         {"l_knee", -2.1642, 0.0698, 37},
    {"l_ankle_pitch", -0.6109, 0.6109, 37},     {"l_ankle_roll", -0.4363, 0.4363, 37},
};

// child body -> parent body of the fused tree (section 2)
const std::map<std::string, std::string> kParents = {
    {"r_hip_1", "root_link"},       {"r_hip_2", "r_hip_1"},         {"r_upper_leg", "r_hip_2"},
    {"r_lower_leg", "r_upper_leg"}, {"r_ankle_1", "r_lower_leg"},   {"r_ankle_2", "r_ankle_1"},
    {"torso_1", "root_link"},       {"torso_2", "torso_1"},         {"chest", "torso_2"},
    {"neck_1", "chest"},            {"neck_2", "neck_1"},           {"head", "neck_2"},
    {"r_shoulder_1", "chest"},      {"r_shoulder_2", "r_shoulder_1"}, {"r_shoulder_3", "r_shoulder_2"},
    {"r_elbow_1", "r_shoulder_3"},  {"r_forearm", "r_elbow_1"},     {"r_wrist_1", "r_forearm"},
    {"r_hand", "r_wrist_1"},        {"l_shoulder_1", "chest"},      {"l_shoulder_2", "l_shoulder_1"},
    {"l_shoulder_3", "l_shoulder_2"}, {"l_elbow_1", "l_shoulder_3"}, {"l_forearm", "l_elbow_1"},
    {"l_wrist_1", "l_forearm"},     {"l_hand", "l_wrist_1"},        {"l_hip_1", "root_link"},
    {"l_hip_2", "l_hip_1"},         {"l_upper_leg", "l_hip_2"},     {"l_lower_leg", "l_upper_leg"},
    {"l_ankle_1", "l_lower_leg"},   {"l_ankle_2", "l_ankle_1"},
};

// the home arm pose of the paper: shoulder pitch -25 deg, roll 20 deg, elbow 50 deg
constexpr double kDeg = M_PI / 180.0;
const std::map<std::string, double> kHomeArm = {
    {"r_shoulder_pitch", -25 * kDeg}, {"r_shoulder_roll", 20 * kDeg}, {"r_elbow", 50 * kDeg},
    {"l_shoulder_pitch", -25 * kDeg}, {"l_shoulder_roll", 20 * kDeg}, {"l_elbow", 50 * kDeg}};

double joint_qpos(const mjModel* model, const mjData* data, const std::string& joint) {
  return data->qpos[model->jnt_qposadr[id_of(model, mjOBJ_JOINT, joint)]];
}

// Stiff joint-space PD towards q_target (per-joint gains by drive size), clamped to forcerange.
void apply_joint_pd(const mjModel* model, mjData* data, const std::vector<double>& q_target) {
  for (int a = 0; a < model->nu; ++a) {
    const int j = model->actuator_trnid[2 * a];
    const std::string n = name_of(model, mjOBJ_JOINT, j);
    double kp = 100, kd = 3;  // shoulders, elbows
    if (n.find("wrist") != std::string::npos) {
      kp = 5, kd = 0.05;
    } else if (n.find("neck") != std::string::npos) {
      kp = 30, kd = 1;
    } else if (n.find("hip") != std::string::npos || n.find("knee") != std::string::npos ||
               n.find("ankle") != std::string::npos || n.find("torso") != std::string::npos) {
      kp = 500, kd = 40;
    }
    const int qa = model->jnt_qposadr[j];
    const double tau = kp * (q_target[qa] - data->qpos[qa]) - kd * data->qvel[model->jnt_dofadr[j]];
    data->ctrl[a] = std::clamp(tau, model->actuator_forcerange[2 * a], model->actuator_forcerange[2 * a + 1]);
  }
}


// World corners of a box geom's bottom face (-z side in the geom frame).
std::vector<Eigen::Vector3d> box_bottom_corners(const mjModel* model, const mjData* data, int geom) {
  const Eigen::Vector3d c = vec3(data->geom_xpos + 3 * geom);
  const Eigen::Matrix3d r = mat3(data->geom_xmat + 9 * geom);
  const mjtNum* s = model->geom_size + 3 * geom;
  std::vector<Eigen::Vector3d> out;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) out.push_back(c + r * Eigen::Vector3d(sx * s[0], sy * s[1], -s[2]));
  return out;
}


// Least-squares point closest to several lines (anchor, direction); also the largest distance.
Eigen::Vector3d nearest_point_to_lines(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& lines,
                                       double* worst_distance) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& [p, d] : lines) {
    const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - d.normalized() * d.normalized().transpose();
    a += proj;
    b += proj * p;
  }
  const Eigen::Vector3d x = a.ldlt().solve(b);
  *worst_distance = 0;
  for (const auto& [p, d] : lines) {
    const Eigen::Vector3d u = d.normalized();
    *worst_distance = std::max(*worst_distance, ((x - p) - u * u.dot(x - p)).norm());
  }
  return x;
}

// ---- tests -----------------------------------------------------------------------------------

TEST(IcubModels, EveryModelLoadsAndSimulatesWithoutErrorOrWarning) {
  const std::vector<std::string> files = all_model_files();
  ASSERT_GE(files.size(), 4u) << "the robot models and the two paper scenes";
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    g_warning_messages = 0;
    ModelPtr model = load(file);
    ASSERT_TRUE(model);
    DataPtr data = make_data(model.get());
    if (model->nkey > 0) mj_resetDataKeyframe(model.get(), data.get(), 0);
    mj_forward(model.get(), data.get());
    EXPECT_EQ(warning_count(data.get()), 0);
    const std::vector<double> q0 = current_qpos(model.get(), data.get());
    for (int step = 0; step < 500; ++step) {
      apply_joint_pd(model.get(), data.get(), q0);
      mj_step(model.get(), data.get());
    }
    EXPECT_EQ(warning_count(data.get()), 0);
    EXPECT_EQ(g_warning_messages, 0) << g_last_warning;
    EXPECT_DOUBLE_EQ(model->opt.timestep, 0.001);
  }
}

TEST(IcubModels, HingeJointsHaveIcubNamesAndUrdfRanges) {
  for (const std::string file : {"icub_fixed.xml", "icub_floating.xml"}) {
    SCOPED_TRACE(file);
    ModelPtr model = load(file);
    ASSERT_TRUE(model);
    const bool floating = file == "icub_floating.xml";
    EXPECT_EQ(model->njnt, floating ? 33 : 32);
    if (floating) {
      EXPECT_EQ(model->jnt_type[0], mjJNT_FREE);
      EXPECT_EQ(model->jnt_bodyid[0], id_of(model.get(), mjOBJ_BODY, "root_link"));
    }
    std::set<std::string> hinge_names;
    for (int j = 0; j < model->njnt; ++j)
      if (model->jnt_type[j] == mjJNT_HINGE) hinge_names.insert(name_of(model.get(), mjOBJ_JOINT, j));
    EXPECT_EQ(hinge_names.size(), 32u);
    for (const auto& fact : kJoints) {
      SCOPED_TRACE(fact.name);
      EXPECT_TRUE(hinge_names.count(fact.name));
      const int j = id_of(model.get(), mjOBJ_JOINT, fact.name);
      ASSERT_GE(j, 0);
      EXPECT_EQ(model->jnt_type[j], mjJNT_HINGE);
      EXPECT_TRUE(model->jnt_limited[j]);
      EXPECT_NEAR(model->jnt_range[2 * j], fact.lower, 1e-4);
      EXPECT_NEAR(model->jnt_range[2 * j + 1], fact.upper, 1e-4);
    }
  }
}

TEST(IcubModels, EveryJointHasATorqueMotorWithRealisticLimits) {
  for (const std::string file : {"icub_fixed.xml", "icub_floating.xml"}) {
    SCOPED_TRACE(file);
    ModelPtr model = load(file);
    ASSERT_TRUE(model);
    EXPECT_EQ(model->nu, 32);
    for (const auto& fact : kJoints) {
      SCOPED_TRACE(fact.name);
      const int a = id_of(model.get(), mjOBJ_ACTUATOR, fact.name);
      ASSERT_GE(a, 0);
      EXPECT_EQ(model->actuator_trntype[a], mjTRN_JOINT);
      EXPECT_EQ(model->actuator_trnid[2 * a], id_of(model.get(), mjOBJ_JOINT, fact.name));
      EXPECT_EQ(model->actuator_dyntype[a], mjDYN_NONE);
      EXPECT_EQ(model->actuator_gaintype[a], mjGAIN_FIXED);
      EXPECT_EQ(model->actuator_biastype[a], mjBIAS_NONE);
      EXPECT_DOUBLE_EQ(model->actuator_gainprm[mjNGAIN * a], 1.0);
      EXPECT_DOUBLE_EQ(model->actuator_gear[6 * a], 1.0);
      EXPECT_TRUE(model->actuator_ctrllimited[a]);
      EXPECT_TRUE(model->actuator_forcelimited[a]);
      EXPECT_DOUBLE_EQ(model->actuator_forcerange[2 * a], -fact.effort);
      EXPECT_DOUBLE_EQ(model->actuator_forcerange[2 * a + 1], fact.effort);
      EXPECT_DOUBLE_EQ(model->actuator_ctrlrange[2 * a], -fact.effort);
      EXPECT_DOUBLE_EQ(model->actuator_ctrlrange[2 * a + 1], fact.effort);
      // passive joint properties: positive damping and reflected motor inertia
      const int dof = model->jnt_dofadr[model->actuator_trnid[2 * a]];
      EXPECT_GT(model->dof_damping[dof], 0.0);
      EXPECT_GT(model->dof_armature[dof], 0.0);
    }
  }
}

TEST(IcubModels, TotalMassMatchesUrdf) {
  for (const std::string file : {"icub_fixed.xml", "icub_floating.xml"}) {
    SCOPED_TRACE(file);
    ModelPtr model = load(file);
    ASSERT_TRUE(model);
    const int root = id_of(model.get(), mjOBJ_BODY, "root_link");
    EXPECT_NEAR(model->body_subtreemass[root], 33.06, 0.05);
    EXPECT_NEAR(model->body_mass[id_of(model.get(), mjOBJ_BODY, "chest")], 7.638, 1e-6);
    EXPECT_NEAR(model->body_mass[id_of(model.get(), mjOBJ_BODY, "r_hand")], 0.248289, 1e-6);
  }
}

TEST(IcubModels, PrincipalInertiasMatchUrdfOrMeshEstimates) {
  ModelPtr model = load("icub_floating.xml");
  ASSERT_TRUE(model);
  // URDF principal moments (real URDF inertia) and mesh estimates (placeholder bodies), kg m^2
  const std::map<std::string, Eigen::Vector3d> principal = {
      {"root_link", {2.547e-02, 1.966e-02, 1.397e-02}},   {"chest", {4.409e-02, 4.303e-02, 2.604e-02}},
      {"r_upper_leg", {6.481e-03, 6.471e-03, 1.452e-03}}, {"l_lower_leg", {4.609e-03, 4.236e-03, 1.485e-03}},
      {"head", {6.807e-03, 6.400e-03, 4.726e-03}},        {"r_forearm", {6.723e-04, 6.016e-04, 3.221e-04}},
      {"r_hand", {4.181e-04, 3.116e-04, 1.491e-04}},      {"l_hand", {4.236e-04, 3.140e-04, 1.518e-04}}};
  for (const auto& [body, expected] : principal) {
    const int b = id_of(model.get(), mjOBJ_BODY, body);
    Eigen::Vector3d moments = vec3(model->body_inertia + 3 * b);
    std::sort(moments.data(), moments.data() + 3, std::greater<>());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(moments[k], expected[k], 5e-3 * expected[k]) << body << " " << k;
  }
  // placeholder bodies no longer carry the URDF's 0.01 kg m^2 per axis
  for (const char* body : {"r_wrist_1", "l_wrist_1", "r_shoulder_1", "neck_1", "r_ankle_2", "r_hip_2"}) {
    const int b = id_of(model.get(), mjOBJ_BODY, body);
    for (int k = 0; k < 3; ++k) EXPECT_LT(model->body_inertia[3 * b + k], 2e-3) << body;
  }
}

// The URDF's visual meshes are drawn (group 1) and do nothing else: no collision, no mass. Each
// sits on its own body: its centre (MuJoCo centres a mesh geom on the mesh's centroid) lies
// within 4.5 cm of the body's centre of mass, which comes from the URDF's inertial data, not its
// meshes (measured: at most 3.9 cm, for the upper arm on the fused shoulder body; under 1 cm for
// most). A wrongly composed fixed-joint transform or a mesh on the wrong body misses by more.
TEST(IcubModels, VisualMeshesAreDrawnOnTheirBodiesAndDoNothingElse) {
  ModelPtr model = load("icub_floating.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  DataPtr data = make_data(m);
  reset_to_key(m, data.get(), "stand");
  mj_forward(m, data.get());
  int meshes = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const bool collides = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    if (m->geom_bodyid[g] == 0) continue;
    if (collides) {
      EXPECT_EQ(m->geom_group[g], 3) << "collision geom " << g << " of " << name_of(m, mjOBJ_BODY, m->geom_bodyid[g]);
      continue;
    }
    if (m->geom_type[g] != mjGEOM_MESH) continue;
    ++meshes;
    EXPECT_EQ(m->geom_group[g], 1);
    const int body = m->geom_bodyid[g];
    const Eigen::Map<const Eigen::Vector3d> centre(data->geom_xpos + 3 * g), com(data->xipos + 3 * body);
    EXPECT_LT((centre - com).norm(), 0.045) << "mesh " << name_of(m, mjOBJ_MESH, m->geom_dataid[g]) << " on body "
                                            << name_of(m, mjOBJ_BODY, body);
  }
  EXPECT_EQ(meshes, 39);
  EXPECT_NEAR(m->body_subtreemass[0], 33.0617, 1e-3);
}

TEST(IcubModels, ForearmsAndHandsCollideWithEnvironmentNotWithEachOther) {
  ModelPtr obstacle = load("scene_obstacle.xml");
  ModelPtr heavy = load("scene_heavy_weight.xml");
  ASSERT_TRUE(obstacle && heavy);
  auto can_collide = [](const mjModel* m, int g1, int g2) {
    return (m->geom_contype[g1] & m->geom_conaffinity[g2]) || (m->geom_contype[g2] & m->geom_conaffinity[g1]);
  };
  auto check = [&](const mjModel* m, const char* environment_geom) {
    const int env = id_of(m, mjOBJ_GEOM, environment_geom);
    int checked = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      const std::string body = name_of(m, mjOBJ_BODY, m->geom_bodyid[g]);
      if (body != "r_hand" && body != "r_forearm" && body != "l_hand" && body != "l_forearm") continue;
      if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // a visual mesh
      EXPECT_TRUE(can_collide(m, g, env)) << body << " vs " << environment_geom;
      ++checked;
    }
    EXPECT_GE(checked, 4);
  };
  check(obstacle.get(), "obstacle_plate");
  check(heavy.get(), "table_top");
  check(heavy.get(), "floor");
  // the carried cube touches the table but not the hand holding it
  const mjModel* m = heavy.get();
  const int cube = id_of(m, mjOBJ_GEOM, "payload_box");
  EXPECT_TRUE(can_collide(m, cube, id_of(m, mjOBJ_GEOM, "table_top")));
  for (int g = 0; g < m->ngeom; ++g) {
    if (name_of(m, mjOBJ_BODY, m->geom_bodyid[g]) == "r_hand") {
      EXPECT_FALSE(can_collide(m, cube, g));
    }
  }
}

TEST(IcubModels, FrameSitesSitOnTheirBodies) {
  ModelPtr model = load("icub_floating.xml");
  ASSERT_TRUE(model);
  const std::map<std::string, std::string> site_body = {
      {"l_sole", "l_ankle_2"}, {"r_sole", "r_ankle_2"}, {"l_hand", "l_hand"}, {"r_hand", "r_hand"}, {"torso", "chest"}};
  for (const auto& [site, body] : site_body) {
    const int s = id_of(model.get(), mjOBJ_SITE, site);
    ASSERT_GE(s, 0);
    EXPECT_EQ(name_of(model.get(), mjOBJ_BODY, model->site_bodyid[s]), body) << site;
  }
}

TEST(IcubModels, BodyTreeIsTheFusedUrdfTree) {
  ModelPtr model = load("icub_floating.xml");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->nbody, 34);  // world + root_link + 32 moving links
  EXPECT_EQ(model->body_parentid[id_of(model.get(), mjOBJ_BODY, "root_link")], 0);
  for (const auto& [child, parent] : kParents) {
    const int c = id_of(model.get(), mjOBJ_BODY, child);
    ASSERT_GE(c, 0);
    EXPECT_EQ(name_of(model.get(), mjOBJ_BODY, model->body_parentid[c]), parent) << child;
    EXPECT_EQ(model->body_jntnum[c], 1) << child;
  }
}

TEST(IcubModels, ZeroPoseMatchesUrdfGeometryInTheRootFrame) {
  ModelPtr model = load("icub_fixed.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  DataPtr data = make_data(m);
  mjData* d = data.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = 0;
  mj_forward(m, d);
  const int root = id_of(m, mjOBJ_BODY, "root_link");
  const Eigen::Vector3d root_pos = vec3(d->xpos + 3 * root);
  const Eigen::Matrix3d root_rot = mat3(d->xmat + 9 * root);
  auto in_root = [&](const Eigen::Vector3d& world) -> Eigen::Vector3d { return root_rot.transpose() * (world - root_pos); };
  constexpr double kTol = 1e-3;

  // the fixed robot faces world +x: root x (backward) is world -x
  EXPECT_NEAR(root_rot(0, 0), -1.0, 1e-9);
  EXPECT_NEAR(root_rot(2, 2), 1.0, 1e-9);

  const std::map<std::string, Eigen::Vector3d> body_origins = {
      {"chest", {-0.0055, 0, 0.082}},              {"neck_1", {-0.01081, 0.0143, 0.2548}},
      {"head", {-0.01081, 0, 0.24195}},            {"r_elbow_1", {-0.02562, 0.08689, 0.01574}},
      {"l_elbow_1", {-0.02562, -0.07539, 0.01574}}, {"r_hand", {-0.01062, 0.0899, -0.12656}},
      {"l_hand", {-0.01092, -0.0899, -0.12656}},   {"r_hip_2", {0.00645, 0.0701, -0.11991}},
      {"l_hip_2", {0.00645, -0.0701, -0.11991}},   {"r_lower_leg", {0.00739, 0.07009, -0.35444}},
      {"l_lower_leg", {0.00728, -0.07018, -0.35444}}, {"r_ankle_1", {0.00739, 0.07009, -0.55494}},
      {"l_ankle_1", {0.00728, -0.07018, -0.55494}}};
  for (const auto& [body, expected] : body_origins) {
    const Eigen::Vector3d p = in_root(vec3(d->xpos + 3 * id_of(m, mjOBJ_BODY, body)));
    EXPECT_LT((p - expected).norm(), kTol) << body << " at " << p.transpose();
  }

  struct SiteFact {
    const char* name;
    Eigen::Vector3d pos;
    Eigen::Matrix3d rot;  // in the root frame
  };
  const std::vector<SiteFact> sites = {
      {"r_sole", {0.00739, 0.07009, -0.61944}, quat_to_matrix(0, 0, 0, -1)},
      {"l_sole", {0.00728, -0.07018, -0.61944}, quat_to_matrix(0, 0, 0, -1)},
      {"r_hand", {-0.00893, 0.08434, -0.18579}, quat_to_matrix(-0.5, -0.5, -0.5, 0.5)},
      {"l_hand", {-0.00923, -0.08434, -0.18579}, quat_to_matrix(0.5, 0.5, 0.5, -0.5)}};
  for (const auto& site : sites) {
    const int s = id_of(m, mjOBJ_SITE, site.name);
    EXPECT_LT((in_root(vec3(d->site_xpos + 3 * s)) - site.pos).norm(), kTol) << site.name;
    const Eigen::Matrix3d rot = root_rot.transpose() * mat3(d->site_xmat + 9 * s);
    EXPECT_LT((rot - site.rot).norm(), 1e-3) << site.name;
  }

  // joint-axis intersections: the shoulder and wrist centres
  auto axis_line = [&](const char* joint) {
    const int j = id_of(m, mjOBJ_JOINT, joint);
    return std::make_pair(in_root(vec3(d->xanchor + 3 * j)), Eigen::Vector3d(root_rot.transpose() * vec3(d->xaxis + 3 * j)));
  };
  struct Centre {
    std::vector<const char*> joints;
    Eigen::Vector3d expected;
  };
  const std::vector<Centre> centres = {
      {{"r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw"}, {-0.01062, 0.10939, 0.1748}},
      {{"l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw"}, {-0.01062, -0.10939, 0.1748}},
      {{"r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw"}, {-0.01062, 0.1094, -0.12656}},
      {{"l_wrist_prosup", "l_wrist_pitch", "l_wrist_yaw"}, {-0.01092, -0.1094, -0.12656}},
      {{"r_hip_pitch", "r_hip_roll"}, {0.00645, 0.0701, -0.11991}},
      {{"r_ankle_pitch", "r_ankle_roll"}, {0.00739, 0.07009, -0.55494}}};
  for (const auto& centre : centres) {
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> lines;
    for (const char* j : centre.joints) lines.push_back(axis_line(j));
    double worst = 0;
    const Eigen::Vector3d x = nearest_point_to_lines(lines, &worst);
    EXPECT_LT((x - centre.expected).norm(), kTol) << centre.joints[0];
    EXPECT_LT(worst, 5e-4) << centre.joints[0] << ": axes do not meet";
  }

  // whole-body centre of mass checks masses and CoM offsets together
  const Eigen::Vector3d com = in_root(vec3(d->subtree_com + 3 * root));
  EXPECT_LT((com - Eigen::Vector3d(0.01206, -0.00004, -0.07673)).norm(), kTol) << com.transpose();

  // sole boxes: 0.160 x 0.072, centred as the URDF box in x/y, bottom face on the sole frame
  for (const char* side : {"r", "l"}) {
    const int g = id_of(m, mjOBJ_GEOM, std::string(side) + "_sole_box");
    const int s = id_of(m, mjOBJ_SITE, std::string(side) + "_sole");
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
    EXPECT_NEAR(2 * m->geom_size[3 * g], 0.160, 1e-9);
    EXPECT_NEAR(2 * m->geom_size[3 * g + 1], 0.072, 1e-9);
    const Eigen::Vector3d centre = in_root(vec3(d->geom_xpos + 3 * g));
    const Eigen::Vector2d expected_xy = side[0] == 'r' ? Eigen::Vector2d(-0.01911, 0.07509) : Eigen::Vector2d(-0.01922, -0.07518);
    EXPECT_LT((centre.head<2>() - expected_xy).norm(), kTol) << side;
    for (const auto& corner : box_bottom_corners(m, d, g))
      EXPECT_NEAR(in_root(corner).z(), in_root(vec3(d->site_xpos + 3 * s)).z(), 1e-6) << side;
  }
}

TEST(IcubModels, KeyframesShareThePaperHomeArmPose) {
  ModelPtr fixed = load("icub_fixed.xml");
  ModelPtr floating = load("icub_floating.xml");
  ASSERT_TRUE(fixed && floating);
  DataPtr df = make_data(fixed.get()), dl = make_data(floating.get());
  reset_to_key(fixed.get(), df.get(), "home");
  reset_to_key(floating.get(), dl.get(), "stand");
  for (const auto& [joint, value] : kHomeArm) {
    EXPECT_NEAR(joint_qpos(fixed.get(), df.get(), joint), value, 1e-5) << joint;
    EXPECT_NEAR(joint_qpos(floating.get(), dl.get(), joint), value, 1e-5) << joint;
  }
  // the home pose puts the right hand in front of the body, clear of it
  const int palm = id_of(fixed.get(), mjOBJ_SITE, "r_hand");
  const int root = id_of(fixed.get(), mjOBJ_BODY, "root_link");
  EXPECT_GT(df->site_xpos[3 * palm] - df->xpos[3 * root], 0.2);
}

TEST(IcubModels, FixedHomePoseHasNoSelfContacts) {
  ModelPtr model = load("icub_fixed.xml");
  ASSERT_TRUE(model);
  DataPtr data = make_data(model.get());
  reset_to_key(model.get(), data.get(), "home");
  EXPECT_EQ(data->ncon, 0);
  // still none after a second of holding the pose
  const std::vector<double> q0 = current_qpos(model.get(), data.get());
  for (int step = 0; step < 1000; ++step) {
    apply_joint_pd(model.get(), data.get(), q0);
    mj_step(model.get(), data.get());
  }
  EXPECT_EQ(data->ncon, 0);
  EXPECT_EQ(warning_count(data.get()), 0);
}

TEST(IcubModels, StandKeyframeRestsFlatOnBothSolesWithComOverSupport) {
  ModelPtr model = load("icub_floating.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  DataPtr data = make_data(m);
  mjData* d = data.get();
  reset_to_key(m, d, "stand");
  std::vector<Eigen::Vector2d> support;
  for (const char* box : {"r_sole_box", "l_sole_box"}) {
    const int g = id_of(m, mjOBJ_GEOM, box);
    for (const auto& corner : box_bottom_corners(m, d, g)) {
      EXPECT_LE(corner.z(), 1e-4) << box << ": not touching the floor";
      EXPECT_GT(corner.z(), -1e-3) << box << ": penetrates the floor by 1 mm or more";
      support.push_back(corner.head<2>());
    }
    const int s = id_of(m, mjOBJ_SITE, std::string(box).substr(0, 6).c_str());
    EXPECT_GT(d->site_xmat[9 * s + 8], 1 - 1e-6) << box << ": sole not flat";
    EXPECT_GT(d->site_xmat[9 * s + 0], 1 - 1e-6) << box << ": sole x not along world +x";
  }
  int floor_contacts_r = 0, floor_contacts_l = 0;
  const int floor = id_of(m, mjOBJ_GEOM, "floor");
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    const int other = g1 == floor ? g2 : g2 == floor ? g1 : -1;
    ASSERT_GE(other, 0) << "contact not with the floor";
    const std::string name = name_of(m, mjOBJ_GEOM, other);
    floor_contacts_r += name == "r_sole_box";
    floor_contacts_l += name == "l_sole_box";
    EXPECT_TRUE(name == "r_sole_box" || name == "l_sole_box") << name << " touches the floor";
  }
  EXPECT_GE(floor_contacts_r, 3);
  EXPECT_GE(floor_contacts_l, 3);
  const int root = id_of(m, mjOBJ_BODY, "root_link");
  const Eigen::Vector2d com(d->subtree_com[3 * root], d->subtree_com[3 * root + 1]);
  EXPECT_GT(depth_in_convex_hull(support, com), 0.03) << "CoM " << com.transpose();
  // knees slightly bent and the pelvis upright
  EXPECT_LT(joint_qpos(m, d, "r_knee"), -0.1);
  EXPECT_LT(joint_qpos(m, d, "l_knee"), -0.1);
  EXPECT_GT(d->xmat[9 * root + 8], 1 - 1e-6);
}

TEST(IcubModels, StiffJointPdHoldsTheStandingRobot) {
  ModelPtr model = load("icub_floating.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  DataPtr data = make_data(m);
  mjData* d = data.get();
  reset_to_key(m, d, "stand");
  const std::vector<double> q0 = current_qpos(m, d);
  const double root_z0 = d->qpos[2];
  const Eigen::Vector2d sole0(d->site_xpos[3 * id_of(m, mjOBJ_SITE, "r_sole")], d->site_xpos[3 * id_of(m, mjOBJ_SITE, "r_sole") + 1]);
  double max_joint_speed_after_1s = 0, max_sink = 0;
  while (d->time < 5.0) {
    apply_joint_pd(m, d, q0);
    mj_step(m, d);
    max_sink = std::max(max_sink, root_z0 - d->qpos[2]);
    if (d->time > 1.0)
      for (int i = 6; i < m->nv; ++i) max_joint_speed_after_1s = std::max(max_joint_speed_after_1s, std::abs(d->qvel[i]));
  }
  EXPECT_LT(max_joint_speed_after_1s, 0.02);
  EXPECT_LT(max_sink, 0.02);
  EXPECT_EQ(warning_count(d), 0);
  const int root = id_of(m, mjOBJ_BODY, "root_link");
  EXPECT_GT(d->xmat[9 * root + 8], 0.999) << "root tilted";
  const int s = id_of(m, mjOBJ_SITE, "r_sole");
  EXPECT_LT((Eigen::Vector2d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1]) - sole0).norm(), 0.005) << "foot slid";
  double deepest = 0;
  for (int c = 0; c < d->ncon; ++c) deepest = std::min(deepest, d->contact[c].dist);
  EXPECT_GT(deepest, -1e-3) << "soles sink into the floor";
}

TEST(IcubModels, ObstaclePlateCollidesWithTheRisingHand) {
  ModelPtr model = load("scene_obstacle.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  DataPtr data = make_data(m);
  mjData* d = data.get();
  const int plate_body = id_of(m, mjOBJ_BODY, "obstacle");
  ASSERT_GE(m->body_mocapid[plate_body], 0) << "obstacle must be a mocap body";
  const int mocap = m->body_mocapid[plate_body];
  const int plate = id_of(m, mjOBJ_GEOM, "obstacle_plate");
  EXPECT_NEAR(2 * m->geom_size[3 * plate], 0.20, 1e-9);
  EXPECT_NEAR(2 * m->geom_size[3 * plate + 1], 0.60, 1e-9);
  EXPECT_NEAR(2 * m->geom_size[3 * plate + 2], 0.01, 1e-9);
  const std::set<std::string> arm_bodies = {"r_hand", "r_wrist_1", "r_forearm", "r_elbow_1"};

  // Raise the right arm (shoulder pitch towards -70 deg) from home; returns the final palm height
  // and whether the plate touched the hand or forearm.
  auto raise_arm = [&](bool with_plate) {
    reset_to_key(m, d, "home");
    const int palm = id_of(m, mjOBJ_SITE, "r_hand");
    const Eigen::Vector3d hand0 = vec3(d->site_xpos + 3 * palm);
    EXPECT_GT((vec3(d->mocap_pos + 3 * mocap) - hand0).norm(), 1.0) << "plate not parked away";
    EXPECT_EQ(d->ncon, 0);
    if (with_plate) {  // teleport the plate 8 cm above the palm frame
      d->mocap_pos[3 * mocap] = hand0.x();
      d->mocap_pos[3 * mocap + 1] = hand0.y();
      d->mocap_pos[3 * mocap + 2] = hand0.z() + 0.08;
    }
    std::vector<double> target = current_qpos(m, d);
    target[m->jnt_qposadr[id_of(m, mjOBJ_JOINT, "r_shoulder_pitch")]] = -70 * kDeg;
    bool touched = false;
    while (d->time < 1.5) {
      apply_joint_pd(m, d, target);
      mj_step(m, d);
      for (int c = 0; c < d->ncon; ++c) {
        const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
        if (g1 != plate && g2 != plate) continue;
        touched |= arm_bodies.count(name_of(m, mjOBJ_BODY, m->geom_bodyid[g1 == plate ? g2 : g1])) > 0;
      }
    }
    EXPECT_EQ(warning_count(d), 0);
    return std::make_pair(d->site_xpos[3 * palm + 2] - hand0.z(), touched);
  };
  const auto [free_rise, free_touch] = raise_arm(false);
  const auto [blocked_rise, blocked_touch] = raise_arm(true);
  EXPECT_FALSE(free_touch);
  EXPECT_GT(free_rise, 0.15) << "without the plate the hand rises well above it";
  EXPECT_TRUE(blocked_touch) << "plate did not collide with the hand/forearm";
  EXPECT_LT(blocked_rise, 0.08) << "hand passed through the plate";
}

TEST(IcubModels, HeavyWeightSceneHasTableAndKeepsRobotCoordinatesFirst) {
  ModelPtr scene = load("scene_heavy_weight.xml");
  ModelPtr robot = load("icub_floating.xml");
  ASSERT_TRUE(scene && robot);
  const mjModel* m = scene.get();
  // the robot's joints keep their qpos/qvel addresses, the payload's free joint comes after them
  for (int j = 0; j < robot->njnt; ++j) {
    const std::string name = name_of(robot.get(), mjOBJ_JOINT, j);
    const int js = id_of(m, mjOBJ_JOINT, name);
    ASSERT_GE(js, 0);
    EXPECT_EQ(m->jnt_qposadr[js], robot->jnt_qposadr[j]) << name;
    EXPECT_EQ(m->jnt_dofadr[js], robot->jnt_dofadr[j]) << name;
  }
  const int payload_joint = id_of(m, mjOBJ_JOINT, "payload");
  EXPECT_EQ(m->jnt_type[payload_joint], mjJNT_FREE);
  EXPECT_EQ(m->jnt_qposadr[payload_joint], robot->nq);
  EXPECT_EQ(m->nq, robot->nq + 7);
  EXPECT_EQ(m->nu, robot->nu);

  const int payload = id_of(m, mjOBJ_BODY, "payload");
  EXPECT_NEAR(m->body_mass[payload], 1.0, 1e-9);
  const int cube = id_of(m, mjOBJ_GEOM, "payload_box");
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(2 * m->geom_size[3 * cube + k], 0.08, 1e-9);
  ASSERT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_WELD);
  EXPECT_TRUE(m->eq_active[0]);

  DataPtr data = make_data(m);
  mjData* d = data.get();
  reset_to_key(m, d, "stand");
  // robot part of the keyframe = icub_floating's stand
  const int rk = id_of(robot.get(), mjOBJ_KEY, "stand");
  for (int i = 0; i < robot->nq; ++i) EXPECT_NEAR(d->qpos[i], robot->key_qpos[robot->nq * rk + i], 1e-9) << i;

  const int top = id_of(m, mjOBJ_GEOM, "table_top");
  EXPECT_NEAR(2 * m->geom_size[3 * top], 0.44, 1e-9);
  EXPECT_NEAR(2 * m->geom_size[3 * top + 1], 0.64, 1e-9);
  EXPECT_NEAR(2 * m->geom_size[3 * top + 2], 0.02, 1e-9);
  const double top_surface = d->geom_xpos[3 * top + 2] + m->geom_size[3 * top + 2];
  EXPECT_GE(top_surface, 0.39);
  EXPECT_LE(top_surface, 0.40);
  const int root = id_of(m, mjOBJ_BODY, "root_link");
  EXPECT_NEAR(d->geom_xpos[3 * top] - d->xpos[3 * root], 0.4, 1e-3) << "table 0.4 m in front";

  // at stand only the soles touch anything (the floor)
  const int table = id_of(m, mjOBJ_BODY, "table");
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    EXPECT_NE(b1, table);
    EXPECT_NE(b2, table);
    EXPECT_NE(b1, payload);
    EXPECT_NE(b2, payload);
  }
  // the cube sits above the table top, clear of it
  EXPECT_GT(d->xpos[3 * payload + 2] - 0.04, top_surface + 0.02);
}

TEST(IcubModels, PayloadWeldHoldsTheCubeOnThePalm) {
  ModelPtr model = load("scene_heavy_weight.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  DataPtr data = make_data(m);
  mjData* d = data.get();
  reset_to_key(m, d, "stand");
  const int palm = id_of(m, mjOBJ_SITE, "r_hand");
  const int payload = id_of(m, mjOBJ_BODY, "payload");
  // held pose: cube centre 4 cm along the palm normal (site z), cube axes = palm axes
  auto weld_error = [&] {
    const Eigen::Matrix3d r = mat3(d->site_xmat + 9 * palm);
    const Eigen::Vector3d expected = vec3(d->site_xpos + 3 * palm) + 0.04 * r.col(2);
    const Eigen::Matrix3d r_err = r.transpose() * mat3(d->xmat + 9 * payload);
    return std::make_pair((vec3(d->xpos + 3 * payload) - expected).norm(), Eigen::AngleAxisd(r_err).angle());
  };
  EXPECT_LT(weld_error().first, 1e-5);
  EXPECT_LT(weld_error().second, 1e-4);
  const Eigen::Vector3d cube0 = vec3(d->xpos + 3 * payload);
  const std::vector<double> q0 = current_qpos(m, d);
  while (d->time < 1.0) {
    apply_joint_pd(m, d, q0);
    mj_step(m, d);
  }
  EXPECT_LT(weld_error().first, 1e-3);
  EXPECT_LT(weld_error().second, 0.01);
  // the 1 kg load moves the hand (the wrist drives give at most 0.65 N.m); the cube follows it
  EXPECT_GT((vec3(d->xpos + 3 * payload) - cube0).norm(), 0.005);
  EXPECT_EQ(warning_count(d), 0);
  const int root = id_of(m, mjOBJ_BODY, "root_link");
  EXPECT_GT(d->xmat[9 * root + 8], 0.999) << "robot tipped over";
}

}  // namespace
