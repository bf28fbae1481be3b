#pragma once
// Shared helpers of the model-layer tests: model paths, random states and finite differences
// that integrate qvel on the configuration manifold exactly as MuJoCo does (mj_integratePos).
#include "../common/shipped_models.hpp"
#include "wbtune/model/kinematics.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace wbtune::model::test {

inline std::string data_file(const std::string& name) {
  return std::string(WBTUNE_SOURCE_DIR) + "/tests/model/data/" + name;
}
inline std::string repo_model(const std::string& name) { return std::string(WBTUNE_SOURCE_DIR) + "/models/" + name; }

// Loads a model file or, for a *.robot.yaml, a robot description.
inline RobotModel load_model_or_description(const std::string& file) {
  return file.ends_with(".robot.yaml") ? RobotModel::load_description(file) : RobotModel::load(file);
}

// Number of free joints that a model file and the files it includes declare (<freejoint> or
// type="free"), read as text: these lists are built when the tests are registered, in every
// test process, where compiling each meshed model would cost far more than the test. The tests
// then load each model and check what they assumed.
inline int declared_free_joints(const std::filesystem::path& file, const std::filesystem::path& model_dir) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = text.find("<!--"); at != std::string::npos; at = text.find("<!--", at)) {
    const std::size_t end = text.find("-->", at);
    text.erase(at, end == std::string::npos ? std::string::npos : end + 3 - at);
  }
  int count = 0;
  for (const std::string token : {"<freejoint", "type=\"free\""})
    for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + 1)) ++count;
  const std::string include = "<include file=\"";
  for (std::size_t at = text.find(include); at != std::string::npos; at = text.find(include, at + 1)) {
    const std::size_t begin = at + include.size();
    count += declared_free_joints(model_dir / text.substr(begin, text.find('"', begin) - begin), model_dir);
  }
  return count;
}
inline int declared_free_joints(const std::string& model_file) {
  return declared_free_joints(model_file, std::filesystem::path(model_file).parent_path());
}

// The shipped robot models: every complete MJCF under models/ with at most one free joint (the
// robot's own base; scenes with free objects are robot + environment, tested by loading them),
// every URDF, then every shipped robot description.
inline std::vector<std::string> shipped_robot_models() {
  std::vector<std::string> robots;
  for (const std::string& file : wbtune::test::shipped_mjcf_models())
    if (declared_free_joints(file) <= 1) robots.push_back(file);
  for (const std::string& file : wbtune::test::shipped_urdf_models()) robots.push_back(file);
  for (const std::string& file : wbtune::test::shipped_descriptions()) robots.push_back(file);
  return robots;
}

// A fresh directory per test, for files the test writes (bad descriptions, bad models).
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("wbtune_model_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

// Relative Frobenius error; the floor keeps all-zero references (world-fixed frames) meaningful.
template <typename A, typename B>
double relative_error(const A& value, const B& reference) {
  return (value - reference).norm() / std::max(reference.norm(), 1e-3);
}

// A random but valid state: joints inside their limits, unit quaternions, velocities in [-1, 1].
inline void random_state(const RobotModel& model, std::mt19937& rng, Eigen::VectorXd& qpos, Eigen::VectorXd& qvel) {
  const mjModel* m = model.mj();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal;
  qpos.resize(m->nq);
  qvel.resize(m->nv);
  for (int j = 0; j < m->njnt; ++j) {
    const int a = m->jnt_qposadr[j];
    switch (m->jnt_type[j]) {
      case mjJNT_FREE: {
        for (int i = 0; i < 3; ++i) qpos[a + i] = m->qpos0[a + i] + 0.3 * unit(rng);
        Eigen::Vector4d q(normal(rng), normal(rng), normal(rng), normal(rng));
        qpos.segment<4>(a + 3) = q.normalized();
        break;
      }
      case mjJNT_BALL: {
        Eigen::Vector4d q(normal(rng), normal(rng), normal(rng), normal(rng));
        qpos.segment<4>(a) = q.normalized();
        break;
      }
      default: {
        double lo = -1.5, hi = 1.5;
        if (m->jnt_limited[j]) {
          lo = m->jnt_range[2 * j];
          hi = m->jnt_range[2 * j + 1];
        }
        const double s = 0.5 * (unit(rng) + 1.0);
        qpos[a] = lo + (0.05 + 0.9 * s) * (hi - lo);  // strictly inside: no limit constraint
      }
    }
  }
  for (int k = 0; k < m->nv; ++k) qvel[k] = unit(rng);
}

inline Eigen::VectorXd integrate(const RobotModel& model, const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel,
                                 double dt) {
  Eigen::VectorXd result = qpos;
  mj_integratePos(model.mj(), result.data(), qvel.data(), dt);
  return result;
}

inline void set_and_update(const RobotModel& model, RobotData& data, const Eigen::VectorXd& qpos,
                           const Eigen::VectorXd& qvel) {
  set_state(model, data, qpos, qvel);
  update(model, data);
}

// World angular displacement taking `from` to `to` (log map of to * from^T).
inline Eigen::Vector3d rotation_difference(const Eigen::Matrix3d& to, const Eigen::Matrix3d& from) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(to * from.transpose()));
  return aa.angle() * aa.axis();
}

// Every body and site of the model: the Jacobian tests check them all.
inline std::vector<Frame> all_frames(const RobotModel& model) {
  std::vector<Frame> frames;
  const mjModel* m = model.mj();
  for (int b = 0; b < m->nbody; ++b)
    if (const char* name = mj_id2name(m, mjOBJ_BODY, b)) frames.push_back(model.frame(name));
  for (int s = 0; s < m->nsite; ++s)
    if (const char* name = mj_id2name(m, mjOBJ_SITE, s)) {
      Frame f = model.frame(name);
      if (f.kind == FrameKind::Site) frames.push_back(f);  // a site named like a body resolves to the body
    }
  return frames;
}

}  // namespace wbtune::model::test
