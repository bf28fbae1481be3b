#pragma once
// Helpers shared by the tests of the shipped MJCF files (test_icub_models.cpp,
// test_strider_models.cpp): loading a file of models/ with no compiler warning, names and ids,
// keyframe resets, MuJoCo's row-major poses as Eigen, and support-polygon depth.
#include "../common/mujoco_handles.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace wbtune::test {

inline const std::string kModelDir = std::string(WBTUNE_SOURCE_DIR) + "/models/";

// A file under models/ (relative name); it must load and the loader must write no warning.
inline ModelPtr load_model_file(const std::string& file) {
  char error[1000] = "";
  ModelPtr model(mj_loadXML((kModelDir + file).c_str(), nullptr, error, sizeof error));
  EXPECT_TRUE(model) << file << ": " << error;
  EXPECT_STREQ(error, "") << file;  // the loader also writes compiler warnings into the buffer
  return model;
}

inline int warning_count(const mjData* data) {
  int total = 0;
  for (int i = 0; i < mjNWARNING; ++i) total += data->warning[i].number;
  return total;
}

inline void reset_to_key(const mjModel* model, mjData* data, const char* key) {
  const int id = mj_name2id(model, mjOBJ_KEY, key);
  ASSERT_GE(id, 0) << "keyframe " << key;
  mj_resetDataKeyframe(model, data, id);
  mj_forward(model, data);
}

inline int id_of(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  EXPECT_GE(id, 0) << name;
  return id;
}

inline std::string name_of(const mjModel* model, mjtObj type, int id) {
  const char* n = mj_id2name(model, type, id);
  return n ? n : "";
}

inline Eigen::Vector3d vec3(const mjtNum* p) { return {p[0], p[1], p[2]}; }
inline Eigen::Matrix3d mat3(const mjtNum* m) {  // MuJoCo matrices are row-major
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return r;
}

inline std::vector<double> current_qpos(const mjModel* model, const mjData* data) {
  return std::vector<double>(data->qpos, data->qpos + model->nq);
}

// Signed distance of p inside the convex hull of pts (2-D, positive inside).
inline double depth_in_convex_hull(std::vector<Eigen::Vector2d> pts, const Eigen::Vector2d& p) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {  // Andrew's monotone chain, counter-clockwise
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  double depth = INFINITY;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    depth = std::min(depth, cross(a, b, p) / (b - a).norm());
  }
  return depth;
}

}  // namespace wbtune::test
