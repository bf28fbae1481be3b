// Checks Strider, the project's own humanoid (models/strider_*.xml, models/strider_*.yaml): names
// unlike iCub's, five joints per leg, masses and height, motors, the robot descriptions' frames and
// contact polygons, contact-free keyframes, standing under a stiff joint PD, the scenes. Raw MuJoCo
// C API and yaml-cpp on purpose: the models must be right independently of wbtune's model layer.
#include "model_file_checks.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace wbtune::test;









double joint_qpos(const mjModel* model, const mjData* data, const std::string& joint) {
  return data->qpos[model->jnt_qposadr[id_of(model, mjOBJ_JOINT, joint)]];
}

// ---- the design (models/README.md, "Strider") -----------------------------------------------
struct JointFact {
  std::string name;
  double lower, upper;  // rad
  double effort;        // motor limit, N.m
};
std::vector<JointFact> joint_facts() {
  std::vector<JointFact> facts;
  for (const std::string side : {"left", "right"}) {
    const double s = side == "left" ? 1 : -1;
    facts.push_back({side + "_hip_roll", s > 0 ? -0.35 : -0.8, s > 0 ? 0.8 : 0.35, 80});
    facts.push_back({side + "_hip_pitch", -1.9, 0.6, 120});
    facts.push_back({side + "_knee", 0.0, 2.3, 120});
    facts.push_back({side + "_ankle_pitch", -0.8, 0.8, 80});
    facts.push_back({side + "_ankle_roll", -0.4, 0.4, 60});
  }
  facts.push_back({"waist_yaw", -1.0, 1.0, 80});
  facts.push_back({"waist_pitch", -0.35, 0.9, 100});
  for (const std::string side : {"left", "right"}) {
    const double s = side == "left" ? 1 : -1;
    facts.push_back({side + "_shoulder_pitch", -3.0, 1.0, 50});
    facts.push_back({side + "_shoulder_roll", s > 0 ? -0.3 : -2.6, s > 0 ? 2.6 : 0.3, 50});
    facts.push_back({side + "_shoulder_yaw", -1.5, 1.5, 30});
    facts.push_back({side + "_elbow", 0.0, 2.3, 30});
    facts.push_back({side + "_wrist_pitch", -1.2, 1.2, 5});
  }
  facts.push_back({"neck_yaw", -1.3, 1.3, 10});
  return facts;  // in qpos order
}
constexpr double kTotalMass = 36.9;  // kg
constexpr double kHeight = 1.225;    // m, sole to the top of the head, straight legs

// Stiff joint-space PD towards q_target, clamped to the motors' forcerange. Legs and waist get
// kp 2000 N.m/rad, kd 60 N.m.s/rad (kd * dt / inertia stays below 2 for the lightest leg link).
void apply_joint_pd(const mjModel* model, mjData* data, const std::vector<double>& q_target) {
  for (int a = 0; a < model->nu; ++a) {
    const int j = model->actuator_trnid[2 * a];
    const std::string n = name_of(model, mjOBJ_JOINT, j);
    double kp = 200, kd = 5;  // shoulders, elbows
    if (n.find("wrist") != std::string::npos) {
      kp = 10, kd = 0.2;
    } else if (n.find("neck") != std::string::npos) {
      kp = 30, kd = 1;
    } else if (n.find("hip") != std::string::npos || n.find("knee") != std::string::npos ||
               n.find("ankle") != std::string::npos || n.find("waist") != std::string::npos) {
      kp = 2000, kd = 60;
    }
    const int qa = model->jnt_qposadr[j];
    const double tau = kp * (q_target[qa] - data->qpos[qa]) - kd * data->qvel[model->jnt_dofadr[j]];
    data->ctrl[a] = std::clamp(tau, model->actuator_forcerange[2 * a], model->actuator_forcerange[2 * a + 1]);
  }
}


double tilt_deg(const mjData* data, int body) { return std::acos(std::min(1.0, data->xmat[9 * body + 8])) * 180 / M_PI; }


// A sole's contact polygon as the robot description lists it (points in the sole frame).
std::vector<Eigen::Vector3d> contact_polygon(const YAML::Node& description, const std::string& sole) {
  std::vector<Eigen::Vector3d> points;
  for (const YAML::Node& p : description["contacts"][sole]) {
    EXPECT_EQ(p.size(), 3u);
    points.emplace_back(p[0].as<double>(), p[1].as<double>(), p[2].as<double>());
  }
  return points;
}

// Every contact of the current state as (body of geom1, body of geom2) names, plus geom names.
std::vector<std::pair<std::string, std::string>> contact_geoms(const mjModel* m, const mjData* d) {
  std::vector<std::pair<std::string, std::string>> out;
  for (int c = 0; c < d->ncon; ++c)
    out.emplace_back(name_of(m, mjOBJ_GEOM, d->contact[c].geom1), name_of(m, mjOBJ_GEOM, d->contact[c].geom2));
  return out;
}

// ---- tests -----------------------------------------------------------------------------------

TEST(StriderModels, JointsAreFivePerLegWithTheirRangesAndNoIcubNames) {
  for (const std::string file : {"strider_fixed.xml", "strider_floating.xml"}) {
    SCOPED_TRACE(file);
    ModelPtr model = load_model_file(file);
    ASSERT_TRUE(model);
    const mjModel* m = model.get();
    const bool floating = file == "strider_floating.xml";
    const std::vector<JointFact> facts = joint_facts();
    EXPECT_EQ(m->njnt, static_cast<int>(facts.size()) + (floating ? 1 : 0));
    EXPECT_EQ(m->nq, 23 + (floating ? 7 : 0));
    EXPECT_EQ(m->nv, 23 + (floating ? 6 : 0));
    const int pelvis = id_of(m, mjOBJ_BODY, "pelvis");
    EXPECT_EQ(m->body_parentid[pelvis], 0);
    if (floating) {  // an unnamed free joint on the pelvis, first
      EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
      EXPECT_EQ(m->jnt_bodyid[0], pelvis);
      EXPECT_EQ(name_of(m, mjOBJ_JOINT, 0), "");
    } else {
      EXPECT_EQ(m->body_jntnum[pelvis], 0);
    }
    const int first = floating ? 1 : 0;
    for (std::size_t k = 0; k < facts.size(); ++k) {
      const JointFact& fact = facts[k];
      SCOPED_TRACE(fact.name);
      const int j = id_of(m, mjOBJ_JOINT, fact.name);
      ASSERT_GE(j, 0);
      EXPECT_EQ(j, first + static_cast<int>(k)) << "qpos order";
      EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
      EXPECT_TRUE(m->jnt_limited[j]);
      EXPECT_NEAR(m->jnt_range[2 * j], fact.lower, 1e-9);
      EXPECT_NEAR(m->jnt_range[2 * j + 1], fact.upper, 1e-9);
    }
    // five joints per leg between the pelvis and the foot, none of them a hip yaw
    for (const std::string side : {"left", "right"}) {
      int joints = 0;
      for (int b = id_of(m, mjOBJ_BODY, side + "_foot"); b != pelvis; b = m->body_parentid[b]) joints += m->body_jntnum[b];
      EXPECT_EQ(joints, 5) << side;
      EXPECT_EQ(mj_name2id(m, mjOBJ_JOINT, (side + "_hip_yaw").c_str()), -1);
    }
    // nothing is named like iCub's frames
    const std::vector<std::pair<mjtObj, int>> kinds = {{mjOBJ_BODY, m->nbody}, {mjOBJ_JOINT, m->njnt}, {mjOBJ_SITE, m->nsite}};
    for (const auto& [type, count] : kinds) {
      for (int i = 0; i < count; ++i) {
        const std::string n = name_of(m, type, i);
        EXPECT_FALSE(n.rfind("r_", 0) == 0 || n.rfind("l_", 0) == 0) << n;
        EXPECT_FALSE(n == "root_link" || n == "chest" || n == "torso" || n == "root") << n;
      }
    }
  }
}

TEST(StriderModels, EveryJointHasARealisticTorqueMotorDampingAndArmature) {
  for (const std::string file : {"strider_fixed.xml", "strider_floating.xml"}) {
    SCOPED_TRACE(file);
    ModelPtr model = load_model_file(file);
    ASSERT_TRUE(model);
    const mjModel* m = model.get();
    EXPECT_EQ(m->nu, 23);
    for (const auto& fact : joint_facts()) {
      SCOPED_TRACE(fact.name);
      const int a = id_of(m, mjOBJ_ACTUATOR, fact.name);
      ASSERT_GE(a, 0);
      EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
      EXPECT_EQ(m->actuator_trnid[2 * a], id_of(m, mjOBJ_JOINT, fact.name));
      EXPECT_EQ(m->actuator_dyntype[a], mjDYN_NONE);
      EXPECT_EQ(m->actuator_gaintype[a], mjGAIN_FIXED);
      EXPECT_EQ(m->actuator_biastype[a], mjBIAS_NONE);
      EXPECT_DOUBLE_EQ(m->actuator_gainprm[mjNGAIN * a], 1.0);
      EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], 1.0);
      EXPECT_TRUE(m->actuator_ctrllimited[a]);
      EXPECT_TRUE(m->actuator_forcelimited[a]);
      EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * a], -fact.effort);
      EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * a + 1], fact.effort);
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -fact.effort);
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], fact.effort);
      const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
      EXPECT_GE(m->dof_damping[dof], 0.5);
      EXPECT_LE(m->dof_damping[dof], 1.0);
      EXPECT_GE(m->dof_armature[dof], 0.01);
      EXPECT_LE(m->dof_armature[dof], 0.05);
    }
  }
}

TEST(StriderModels, MassHeightAndInertiasArePlausible) {
  ModelPtr model = load_model_file("strider_fixed.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  EXPECT_NEAR(m->body_subtreemass[id_of(m, mjOBJ_BODY, "pelvis")], kTotalMass, 1e-6);
  EXPECT_NEAR(m->body_mass[id_of(m, mjOBJ_BODY, "upper_body")], 9.0, 1e-9);
  EXPECT_NEAR(m->body_mass[id_of(m, mjOBJ_BODY, "right_hand")], 0.4, 1e-9);
  EXPECT_NEAR(m->body_subtreemass[id_of(m, mjOBJ_BODY, "left_hip")], 7.0, 1e-9);
  EXPECT_NEAR(m->body_subtreemass[id_of(m, mjOBJ_BODY, "right_shoulder")], 3.2, 1e-9);
  for (int b = 1; b < m->nbody; ++b) {
    SCOPED_TRACE(name_of(m, mjOBJ_BODY, b));
    EXPECT_GE(m->body_mass[b], 0.3);
    const Eigen::Vector3d i = vec3(m->body_inertia + 3 * b);
    EXPECT_GT(i.minCoeff(), 0.0);
    // principal moments of a real body satisfy the triangle inequality; a primitive of the
    // body's mass and size gives them, so none exceeds m r^2 with r = 0.2 m
    EXPECT_LE(i.maxCoeff(), i.sum() - i.maxCoeff() + 1e-12);
    EXPECT_LT(i.maxCoeff(), m->body_mass[b] * 0.04);
  }
  DataPtr data = make_data(m);
  mjData* d = data.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = 0;  // straight legs, arms hanging
  mj_forward(m, d);
  const int head = id_of(m, mjOBJ_GEOM, "head_geom");
  const double top = d->geom_xpos[3 * head + 2] + m->geom_size[3 * head];
  const double sole = d->site_xpos[3 * id_of(m, mjOBJ_SITE, "left_foot_sole") + 2];
  EXPECT_NEAR(top - sole, kHeight, 1e-3);
  EXPECT_NEAR(sole, 0.005, 1e-9) << "pelvis welded 5 mm higher than the straight-leg standing height";
  for (int g = 0; g < m->ngeom; ++g) {  // nothing is higher than the head
    const double extent = m->geom_type[g] == mjGEOM_SPHERE ? m->geom_size[3 * g] : m->geom_rbound[g];
    EXPECT_LE(d->geom_xpos[3 * g + 2] + extent, top + 1e-9) << name_of(m, mjOBJ_GEOM, g);
  }
  // the whole-body CoM at q = 0 is above the middle of the feet (the arms hang at the sides)
  const int pelvis = id_of(m, mjOBJ_BODY, "pelvis");
  EXPECT_NEAR(d->subtree_com[3 * pelvis + 1], 0.0, 1e-9);
  EXPECT_NEAR(d->subtree_com[3 * pelvis], 0.0020, 2e-4);
  EXPECT_NEAR(d->subtree_com[3 * pelvis + 2] - d->xpos[3 * pelvis + 2], -0.0072, 2e-4);
}

TEST(StriderModels, RobotGeomsCollideOnlyWithTheEnvironment) {
  ModelPtr model = load_model_file("scene_strider_obstacle.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  auto can_collide = [m](int g1, int g2) {
    return (m->geom_contype[g1] & m->geom_conaffinity[g2]) || (m->geom_contype[g2] & m->geom_conaffinity[g1]);
  };
  const int floor = id_of(m, mjOBJ_GEOM, "floor"), plate = id_of(m, mjOBJ_GEOM, "obstacle_plate");
  std::vector<int> robot;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] != 0 && g != plate) robot.push_back(g);
  EXPECT_GE(robot.size(), 20u);
  for (int g : robot) {
    EXPECT_TRUE(can_collide(g, floor)) << name_of(m, mjOBJ_GEOM, g);
    EXPECT_TRUE(can_collide(g, plate)) << name_of(m, mjOBJ_GEOM, g);
    for (int h : robot) EXPECT_FALSE(can_collide(g, h)) << name_of(m, mjOBJ_GEOM, g) << " " << name_of(m, mjOBJ_GEOM, h);
  }
  EXPECT_TRUE(can_collide(plate, plate)) << "environment class collides with everything";
}

// The robot descriptions: the model they name loads, its base is what they say, every frame is
// a body or a site, and each contact polygon lies on its foot box's bottom face, inside it.
TEST(StriderModels, DescriptionsNameFramesAndContactPolygonsOnTheFootBoxes) {
  for (const std::string yaml : {"strider_fixed.robot.yaml", "strider_floating.robot.yaml"}) {
    SCOPED_TRACE(yaml);
    const YAML::Node description = YAML::LoadFile(kModelDir + yaml);
    const std::string file = description["model"].as<std::string>();
    const bool floating = description["base"].as<std::string>() == "floating";
    EXPECT_EQ(file, floating ? "strider_floating.xml" : "strider_fixed.xml");
    ModelPtr model = load_model_file(file);
    ASSERT_TRUE(model);
    const mjModel* m = model.get();
    EXPECT_EQ(m->njnt > 0 && m->jnt_type[0] == mjJNT_FREE, floating);
    EXPECT_EQ(description["root"].as<std::string>(), "pelvis");
    EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "pelvis"), 0);
    const std::map<std::string, std::string> expected_frames = {
        {"left_hand", "left_palm"},        {"right_hand", "right_palm"}, {"left_sole", "left_foot_sole"},
        {"right_sole", "right_foot_sole"}, {"torso", "upper_body"},      {"pelvis", "pelvis"}};
    EXPECT_EQ(description["frames"].size(), expected_frames.size());
    for (const auto& [key, name] : expected_frames) {
      EXPECT_EQ(description["frames"][key].as<std::string>(), name) << key;
      EXPECT_TRUE(mj_name2id(m, mjOBJ_BODY, name.c_str()) >= 0 || mj_name2id(m, mjOBJ_SITE, name.c_str()) >= 0) << name;
    }
    const std::string key = description["keyframe"].as<std::string>();
    EXPECT_EQ(key, floating ? "stand" : "home");
    EXPECT_EQ(description["collisions"].as<std::string>(), "as_model");

    DataPtr data = make_data(m);
    mjData* d = data.get();
    reset_to_key(m, d, key.c_str());
    for (const std::string side : {"left", "right"}) {
      SCOPED_TRACE(side);
      const std::vector<Eigen::Vector3d> polygon = contact_polygon(description, side + "_sole");
      ASSERT_EQ(polygon.size(), 6u) << "a hexagon";
      const int site = id_of(m, mjOBJ_SITE, side + "_foot_sole");
      const int box = id_of(m, mjOBJ_GEOM, side + "_foot_box");
      EXPECT_EQ(m->site_bodyid[site], id_of(m, mjOBJ_BODY, side + "_foot"));
      EXPECT_EQ(m->geom_type[box], mjGEOM_BOX);
      EXPECT_NEAR(2 * m->geom_size[3 * box], 0.20, 1e-9);
      EXPECT_NEAR(2 * m->geom_size[3 * box + 1], 0.10, 1e-9);
      const Eigen::Vector3d half = vec3(m->geom_size + 3 * box);
      const Eigen::Matrix3d rs = mat3(d->site_xmat + 9 * site), rb = mat3(d->geom_xmat + 9 * box);
      const Eigen::Vector3d ps = vec3(d->site_xpos + 3 * site), pb = vec3(d->geom_xpos + 3 * box);
      EXPECT_LT((rs - rb).norm(), 1e-9) << "sole frame axes = foot box axes";
      // the sole frame's origin is the centre of the bottom face
      EXPECT_LT((rb.transpose() * (ps - pb) - Eigen::Vector3d(0, 0, -half.z())).norm(), 1e-9);
      std::vector<Eigen::Vector2d> xy;
      for (const Eigen::Vector3d& p : polygon) {
        EXPECT_EQ(p.z(), 0.0);
        const Eigen::Vector3d in_box = rb.transpose() * (ps + rs * p - pb);
        EXPECT_NEAR(in_box.z(), -half.z(), 1e-9) << "on the bottom face";
        EXPECT_LE(std::abs(in_box.x()), half.x() - 0.004) << "inside the face";
        EXPECT_LE(std::abs(in_box.y()), half.y() - 0.004) << "inside the face";
        xy.push_back(p.head<2>());
      }
      // convex (every point a hull vertex, counter-clockwise) and not a rectangle
      for (std::size_t i = 0; i < xy.size(); ++i) {
        const Eigen::Vector2d a = xy[i], b = xy[(i + 1) % xy.size()], c = xy[(i + 2) % xy.size()];
        EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 1e-6) << "vertex " << i + 1;
      }
      EXPECT_GT(depth_in_convex_hull(xy, Eigen::Vector2d::Zero()), 0.025);  // the sole centre 3 cm from the nearest edge (half-width 0.03 m)
    }
  }
}

TEST(StriderModels, FixedHomeHasTheHandsInFrontAndNoContacts) {
  for (const std::string file : {"strider_fixed.xml", "scene_strider_reach.xml", "scene_strider_obstacle.xml"}) {
    SCOPED_TRACE(file);
    ModelPtr model = load_model_file(file);
    ASSERT_TRUE(model);
    const mjModel* m = model.get();
    DataPtr data = make_data(m);
    mjData* d = data.get();
    reset_to_key(m, d, "home");
    EXPECT_EQ(d->ncon, 0);
    const int pelvis = id_of(m, mjOBJ_BODY, "pelvis");
    EXPECT_LT((vec3(d->xpos + 3 * pelvis) - Eigen::Vector3d(0, 0, 0.65)).norm(), 1e-12);
    // elbows bent 1.3 rad, legs straight
    EXPECT_NEAR(joint_qpos(m, d, "right_elbow"), 1.3, 1e-12);
    EXPECT_NEAR(joint_qpos(m, d, "left_elbow"), 1.3, 1e-12);
    EXPECT_NEAR(joint_qpos(m, d, "right_knee"), 0.0, 1e-12);
    const Eigen::Vector3d right = vec3(d->site_xpos + 3 * id_of(m, mjOBJ_SITE, "right_palm"));
    const Eigen::Vector3d left = vec3(d->site_xpos + 3 * id_of(m, mjOBJ_SITE, "left_palm"));
    EXPECT_LT((right - Eigen::Vector3d(0.2986, -0.1864, 0.8172)).norm(), 1e-3) << right.transpose();
    EXPECT_LT((left - Eigen::Vector3d(0.2986, 0.1864, 0.8172)).norm(), 1e-3) << left.transpose();
    // in front of the upper body's box
    const int chest = id_of(m, mjOBJ_GEOM, "upper_body_geom");
    EXPECT_GT(right.x() - d->geom_xpos[3 * chest], m->geom_size[3 * chest] + 0.15);
    const std::vector<double> q0 = current_qpos(m, d);
    for (int step = 0; step < 1000; ++step) {
      apply_joint_pd(m, d, q0);
      mj_step(m, d);
    }
    EXPECT_EQ(d->ncon, 0);
    EXPECT_EQ(warning_count(d), 0);
    EXPECT_LT((vec3(d->site_xpos + 3 * id_of(m, mjOBJ_SITE, "right_palm")) - right).norm(), 0.01);
  }
  // the reach table is in front of and below the home palms
  ModelPtr model = load_model_file("scene_strider_reach.xml");
  ASSERT_TRUE(model);
  DataPtr data = make_data(model.get());
  reset_to_key(model.get(), data.get(), "home");
  const int top = id_of(model.get(), mjOBJ_GEOM, "table_top");
  const double surface = data->geom_xpos[3 * top + 2] + model->geom_size[3 * top + 2];
  EXPECT_NEAR(surface, 0.60, 1e-9);
  const double palm_z = data->site_xpos[3 * id_of(model.get(), mjOBJ_SITE, "right_palm") + 2];
  EXPECT_GT(palm_z - surface, 0.15);
}

TEST(StriderModels, StandKeyframeRestsOnBothFeetOnlyWithTheComOverTheMiddle) {
  for (const std::string file : {"strider_floating.xml", "scene_strider_balance.xml"}) {
    SCOPED_TRACE(file);
    ModelPtr model = load_model_file(file);
    ASSERT_TRUE(model);
    const mjModel* m = model.get();
    DataPtr data = make_data(m);
    mjData* d = data.get();
    reset_to_key(m, d, "stand");
    const YAML::Node description = YAML::LoadFile(kModelDir + "strider_floating.robot.yaml");
    std::vector<Eigen::Vector2d> support;
    Eigen::Vector2d sole_middle = Eigen::Vector2d::Zero();
    for (const std::string side : {"left", "right"}) {
      const int site = id_of(m, mjOBJ_SITE, side + "_foot_sole");
      const Eigen::Matrix3d r = mat3(d->site_xmat + 9 * site);
      EXPECT_GT(r(2, 2), 1 - 1e-9) << side << ": sole not flat";
      EXPECT_GT(r(0, 0), 1 - 1e-9) << side << ": sole x not along world +x";
      EXPECT_NEAR(d->site_xpos[3 * site + 2], -0.0005, 2e-6) << side << ": 0.5 mm into the floor";
      for (const Eigen::Vector3d& p : contact_polygon(description, side + "_sole"))
        support.push_back((vec3(d->site_xpos + 3 * site) + r * p).head<2>());
      sole_middle += 0.5 * vec3(d->site_xpos + 3 * site).head<2>();
    }
    std::map<std::string, int> floor_contacts;
    for (const auto& [g1, g2] : contact_geoms(m, d)) {
      EXPECT_EQ(g1, "floor") << g1 << " - " << g2;
      EXPECT_TRUE(g2 == "left_foot_box" || g2 == "right_foot_box") << g2 << " touches the " << g1;
      ++floor_contacts[g2];
    }
    EXPECT_EQ(floor_contacts["left_foot_box"], 4);
    EXPECT_EQ(floor_contacts["right_foot_box"], 4);
    const int pelvis = id_of(m, mjOBJ_BODY, "pelvis");
    const Eigen::Vector2d com(d->subtree_com[3 * pelvis], d->subtree_com[3 * pelvis + 1]);
    EXPECT_LT((com - sole_middle).norm(), 1e-4) << "CoM " << com.transpose() << " soles " << sole_middle.transpose();
    EXPECT_GT(depth_in_convex_hull(support, com), 0.05);  // the CoM 6 cm from the hull of both polygons
    EXPECT_NEAR(d->subtree_com[3 * pelvis + 2], 0.641, 2e-3);
    EXPECT_NEAR(joint_qpos(m, d, "left_knee"), 0.35, 1e-9);
    EXPECT_NEAR(joint_qpos(m, d, "right_knee"), 0.35, 1e-9);
    EXPECT_GT(d->xmat[9 * pelvis + 8], 1 - 1e-9) << "pelvis upright";
    EXPECT_GT(d->xmat[9 * pelvis + 0], 1 - 1e-9) << "facing +x";
    // same arm pose as the fixed robot's home
    for (const std::string side : {"left", "right"}) {
      EXPECT_NEAR(joint_qpos(m, d, side + "_shoulder_pitch"), -0.3, 1e-9);
      EXPECT_NEAR(joint_qpos(m, d, side + "_elbow"), 1.3, 1e-9);
    }
  }
}

TEST(StriderModels, StiffJointPdKeepsTheFloatingRobotStanding) {
  ModelPtr model = load_model_file("strider_floating.xml");
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  DataPtr data = make_data(m);
  mjData* d = data.get();
  reset_to_key(m, d, "stand");
  const std::vector<double> q0 = current_qpos(m, d);
  const int pelvis = id_of(m, mjOBJ_BODY, "pelvis");
  const double z0 = d->xpos[3 * pelvis + 2];
  const int sole = id_of(m, mjOBJ_SITE, "right_foot_sole");
  const Eigen::Vector2d sole0 = vec3(d->site_xpos + 3 * sole).head<2>();
  double max_height_change = 0, max_tilt = 0, deepest = 0, max_joint_speed_after_1s = 0;
  while (d->time < 3.0) {
    apply_joint_pd(m, d, q0);
    mj_step(m, d);
    max_height_change = std::max(max_height_change, std::abs(d->xpos[3 * pelvis + 2] - z0));
    max_tilt = std::max(max_tilt, tilt_deg(d, pelvis));
    for (int c = 0; c < d->ncon; ++c) deepest = std::min(deepest, d->contact[c].dist);
    if (d->time > 1.0)
      for (int i = 6; i < m->nv; ++i) max_joint_speed_after_1s = std::max(max_joint_speed_after_1s, std::abs(d->qvel[i]));
  }
  EXPECT_LT(max_height_change, 0.01);
  EXPECT_LT(max_tilt, 2.0);
  EXPECT_LT(max_joint_speed_after_1s, 0.02);
  EXPECT_GT(deepest, -1e-3) << "feet sink into the floor";
  EXPECT_LT((vec3(d->site_xpos + 3 * sole).head<2>() - sole0).norm(), 0.005) << "foot slid";
  EXPECT_EQ(warning_count(d), 0);
  for (const auto& [g1, g2] : contact_geoms(m, d))
    EXPECT_TRUE(g2 == "left_foot_box" || g2 == "right_foot_box") << g1 << " - " << g2;
}

TEST(StriderModels, BalanceSceneKeepsTheRobotCoordinatesFirst) {
  ModelPtr scene = load_model_file("scene_strider_balance.xml");
  ModelPtr robot = load_model_file("strider_floating.xml");
  ASSERT_TRUE(scene && robot);
  EXPECT_EQ(scene->nq, robot->nq);
  EXPECT_EQ(scene->nv, robot->nv);
  EXPECT_EQ(scene->nu, robot->nu);
  for (int j = 0; j < robot->njnt; ++j) {
    const std::string name = name_of(robot.get(), mjOBJ_JOINT, j);
    EXPECT_EQ(name_of(scene.get(), mjOBJ_JOINT, j), name);
    EXPECT_EQ(scene->jnt_qposadr[j], robot->jnt_qposadr[j]) << name;
    EXPECT_EQ(scene->jnt_dofadr[j], robot->jnt_dofadr[j]) << name;
  }
  const int ks = id_of(scene.get(), mjOBJ_KEY, "stand"), kr = id_of(robot.get(), mjOBJ_KEY, "stand");
  for (int i = 0; i < robot->nq; ++i) EXPECT_EQ(scene->key_qpos[scene->nq * ks + i], robot->key_qpos[robot->nq * kr + i]);
  ASSERT_GE(id_of(scene.get(), mjOBJ_BODY, "table"), 0);
  ASSERT_GE(id_of(scene.get(), mjOBJ_GEOM, "table_top"), 0);
}

TEST(StriderModels, ObstaclePlateIsParkedAwayAndBlocksTheRisingHand) {
  ModelPtr model = load_model_file("scene_strider_obstacle.xml");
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
  const std::set<std::string> arm = {"right_hand", "right_forearm", "right_upper_arm"};
  // raise the right arm (shoulder pitch to -1.2 rad) from home; final palm rise and whether the
  // plate touched the arm
  auto raise_arm = [&](bool with_plate) {
    reset_to_key(m, d, "home");
    const int palm = id_of(m, mjOBJ_SITE, "right_palm");
    const Eigen::Vector3d hand0 = vec3(d->site_xpos + 3 * palm);
    EXPECT_GT((vec3(d->mocap_pos + 3 * mocap) - hand0).norm(), 1.0) << "plate not parked away";
    if (with_plate) {  // 8 cm above the palm
      d->mocap_pos[3 * mocap] = hand0.x();
      d->mocap_pos[3 * mocap + 1] = hand0.y();
      d->mocap_pos[3 * mocap + 2] = hand0.z() + 0.08;
    }
    std::vector<double> target = current_qpos(m, d);
    target[m->jnt_qposadr[id_of(m, mjOBJ_JOINT, "right_shoulder_pitch")]] = -1.2;
    bool touched = false;
    while (d->time < 1.5) {
      apply_joint_pd(m, d, target);
      mj_step(m, d);
      for (int c = 0; c < d->ncon; ++c) {
        const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
        if (g1 != plate && g2 != plate) continue;
        touched |= arm.count(name_of(m, mjOBJ_BODY, m->geom_bodyid[g1 == plate ? g2 : g1])) > 0;
      }
    }
    EXPECT_EQ(warning_count(d), 0);
    return std::make_pair(d->site_xpos[3 * palm + 2] - hand0.z(), touched);
  };
  const auto [free_rise, free_touch] = raise_arm(false);
  const auto [blocked_rise, blocked_touch] = raise_arm(true);
  EXPECT_FALSE(free_touch);
  EXPECT_GT(free_rise, 0.15);
  EXPECT_TRUE(blocked_touch);
  EXPECT_LT(blocked_rise, 0.08) << "hand passed through the plate";
}

}  // namespace
