// The off-screen renderer really draws the scene: the robot and the plate are in the pixels.
#include "png_check.hpp"
#include "results_fixture.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/report/camera_view.hpp"
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/offscreen_renderer.hpp"
#include "wbtune/report/results_reader.hpp"
#include "wbtune/report/snapshot_strip.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace wbtune::report {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

struct Scene {
  std::unique_ptr<mjModel, void (*)(mjModel*)> model{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> data{nullptr, mj_deleteData};
};

Scene load_scene() {
  Scene scene;
  char error[1000] = "";
  scene.model.reset(mj_loadXML(testing::scene_model_path().c_str(), nullptr, error, sizeof error));
  if (!scene.model) throw std::runtime_error(error);
  scene.data.reset(mj_makeData(scene.model.get()));
  const int key = mj_name2id(scene.model.get(), mjOBJ_KEY, "home");
  if (key >= 0) mj_resetDataKeyframe(scene.model.get(), scene.data.get(), key);
  return scene;
}

// Pixels whose colour differs by more than `threshold` in some channel.
int differing_pixels(const RgbImage& a, const RgbImage& b, int threshold = 24) {
  int count = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 3) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs = differs || std::abs(a.pixels[i + c] - b.pixels[i + c]) > threshold;
    count += differs;
  }
  return count;
}

// The plate's yellow (rgba 0.95 0.8 0.1) under any lighting: red and green well above blue.
int yellow_pixels(const RgbImage& image) {
  int count = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
    const int r = image.pixels[i], g = image.pixels[i + 1], b = image.pixels[i + 2];
    count += r > 120 && g > 90 && b < 0.5 * g && r > b + 70;
  }
  return count;
}

// Moves every robot geom (not the world's, not the mocap plate's) into group 5 and hides it.
void hide_robot(mjModel& model, mjvOption& option) {
  for (int g = 0; g < model.ngeom; ++g) {
    const int body = model.geom_bodyid[g];
    if (body > 0 && model.body_mocapid[body] < 0) model.geom_group[g] = 5;
  }
  option.geomgroup[5] = 0;
}

TEST(OffscreenRenderer, TheRobotCoversTheMiddleOfTheFrameAndDiffersFromTheBackground) {
  Scene scene = load_scene();
  mj_forward(scene.model.get(), scene.data.get());
  OffscreenRenderer renderer(*scene.model, 240, 320);
  const CameraView camera = default_camera(*scene.model, *scene.data);
  const RgbImage with_robot = renderer.render(*scene.data, camera);
  hide_robot(*scene.model, renderer.options());
  const RgbImage without_robot = renderer.render(*scene.data, camera);
  ASSERT_EQ(with_robot.width, 240);
  ASSERT_EQ(with_robot.height, 320);
  EXPECT_GT(testing::grey_variance(without_robot), 1.0);  // floor and sky are not blank either

  const int total = with_robot.width * with_robot.height;
  const int changed = differing_pixels(with_robot, without_robot);
  // The default camera frames the robot: it fills a good part of the frame, not all of it.
  EXPECT_GT(changed, total / 20);
  EXPECT_LT(changed, total * 3 / 4);
  // ...and sits in the middle: the centre pixel column crosses the robot.
  int centre_changed = 0;
  for (int y = 0; y < with_robot.height; ++y) {
    const std::uint8_t* a = with_robot.at(with_robot.width / 2, y);
    const std::uint8_t* b = without_robot.at(with_robot.width / 2, y);
    centre_changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 40;
  }
  EXPECT_GT(centre_changed, with_robot.height / 4);
}

using Vec3 = std::array<double, 3>;
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 scaled(const Vec3& a, double s) { return {s * a[0], s * a[1], s * a[2]}; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 normalized(const Vec3& a) { return scaled(a, 1.0 / std::sqrt(dot(a, a))); }

// Issue 13 item 6a: the view a scenario without report.camera gets, on every shipped scene at
// its first keyframe, checked with MuJoCo's free-camera geometry (forward = (cos e cos a,
// cos e sin a, sin e), eye = lookat - distance * forward): it looks at a point inside the
// robot's extent (the box of its body origins, 5 cm margin), every body origin is in front of
// the eye and inside the vertical and horizontal field of view of a 240 x 320 frame, and the
// robot is not a speck (its body origins span at least a third of the frame's height).
TEST(DefaultCamera, LooksAtTheRobotAndFitsEveryBodyInTheFrame) {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(fs::path(WBTUNE_SOURCE_DIR) / "models"))
    if (entry.path().filename().string().starts_with("scene_") && entry.path().extension() == ".xml")
      scenes.push_back(entry.path());
  ASSERT_GE(scenes.size(), 2u) << "the shipped scenes were not found";
  for (const fs::path& file : scenes) {
    char error[1000] = "";
    std::unique_ptr<mjModel, void (*)(mjModel*)> model(mj_loadXML(file.c_str(), nullptr, error, sizeof error), mj_deleteModel);
    ASSERT_TRUE(model) << file << ": " << error;
    std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(model.get()), mj_deleteData);
    if (model->nkey > 0) mj_resetDataKeyframe(model.get(), data.get(), 0);
    mj_forward(model.get(), data.get());
    const CameraView view = default_camera(*model, *data);

    const double deg = M_PI / 180.0, az = view.azimuth * deg, el = view.elevation * deg;
    const Vec3 forward{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    const Vec3 right = normalized(cross(forward, {0.0, 0.0, 1.0})), up = cross(right, forward);
    const Vec3& lookat = view.lookat;
    const Vec3 eye = minus(lookat, scaled(forward, view.distance));
    const double tan_half_v = std::tan(0.5 * model->vis.global.fovy * deg), tan_half_h = tan_half_v * 240.0 / 320.0;
    Vec3 low{1e9, 1e9, 1e9}, high{-1e9, -1e9, -1e9};
    double lowest = 1e9, highest = -1e9;
    int bodies = 0;
    for (int b = 1; b < model->nbody; ++b) {
      if (model->body_mocapid[b] >= 0) continue;  // the plate, the goal marker: not the robot
      const Vec3 p{data->xpos[3 * b], data->xpos[3 * b + 1], data->xpos[3 * b + 2]};
      for (int k = 0; k < 3; ++k) {
        low[k] = std::min(low[k], p[k]);
        high[k] = std::max(high[k], p[k]);
      }
      const Vec3 v = minus(p, eye);
      const double depth = dot(v, forward);
      const char* name = mj_id2name(model.get(), mjOBJ_BODY, b);
      ASSERT_GT(depth, 0.1) << file << ": body " << (name ? name : "?") << " is behind the camera";
      const double vertical = dot(v, up) / depth, horizontal = dot(v, right) / depth;
      EXPECT_LT(std::abs(vertical), tan_half_v) << file << ": body " << (name ? name : "?");
      EXPECT_LT(std::abs(horizontal), tan_half_h) << file << ": body " << (name ? name : "?");
      lowest = std::min(lowest, vertical);
      highest = std::max(highest, vertical);
      ++bodies;
    }
    ASSERT_GT(bodies, 10) << file;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(lookat[k], low[k] - 0.05) << file << ": lookat axis " << k;
      EXPECT_LE(lookat[k], high[k] + 0.05) << file << ": lookat axis " << k;
    }
    EXPECT_GT(highest - lowest, 2.0 * tan_half_v / 3.0) << file << ": the robot fills too little of the frame";
  }
}

TEST(OffscreenRenderer, ThePlateAppearsOnceTheQposFileMovesItInFront) {
  const fs::path dir = testing::make_results_dir("plate", {.surrogate = false, .trial_csv = false});
  Scene scene = load_scene();
  const CsvTable table = read_csv(trial_qpos_csv_path(dir, 0));
  const QposColumns columns = map_qpos_columns(*scene.model, table);
  ASSERT_EQ(columns.mocap.size(), 3u);
  OffscreenRenderer renderer(*scene.model, 240, 320);
  const CameraView camera{{0.0, -0.1, 0.75}, 1.7, 150.0, -15.0};

  apply_row(*scene.model, *scene.data, columns, table.rows[nearest_row(table, columns, 0.5)]);
  const int before = yellow_pixels(renderer.render(*scene.data, camera));
  apply_row(*scene.model, *scene.data, columns, table.rows[nearest_row(table, columns, 1.5)]);
  EXPECT_NEAR(scene.data->mocap_pos[2], table.rows[nearest_row(table, columns, 1.5)][table.column("mocap_obstacle_z")], 1e-12);
  const int after = yellow_pixels(renderer.render(*scene.data, camera));
  EXPECT_EQ(before, 0);  // parked 5 m to the left, out of view
  EXPECT_GT(after, 500);
}

TEST(SnapshotStrip, FramesSitSideBySideAndShowDifferentPoses) {
  const fs::path dir = testing::make_results_dir("strip", {.surrogate = false, .trial_csv = false});
  Scene scene = load_scene();
  const CsvTable table = read_csv(trial_qpos_csv_path(dir, 7));
  OffscreenRenderer renderer(*scene.model, 160, 200);
  const CameraView camera{{0.0, -0.1, 0.75}, 1.7, 150.0, -15.0};
  const RgbImage strip =
      render_snapshot_strip(renderer, *scene.model, *scene.data, table, {0.0, 2.0}, camera, "");
  ASSERT_EQ(strip.width, 2 * 160 + 4);
  ASSERT_EQ(strip.height, 200);
  RgbImage first(160, 200), second(160, 200);
  first.paste(strip, 0, 0);
  second.paste(strip, -(160 + 4), 0);
  // The arm has risen between the two times: a visible part of the frame changed.
  EXPECT_GT(differing_pixels(first, second), 300);
}

// A pose log's qpos columns are found by their names (common/trial_log_columns.hpp), in
// whatever order they come; a column named after no joint of the model is an error naming it.
TEST(SnapshotStrip, QposColumnsAreFoundByNameInAnyOrder) {
  Scene scene = load_scene();
  const mjModel& m = *scene.model;
  ASSERT_EQ(m.nq, m.njnt);  // the scene's joints are hinges: one qpos entry each
  const fs::path file = fs::temp_directory_path() / "wbtune_report_reordered_qpos.csv";
  {
    std::ofstream out(file);
    out << "t";
    for (int j = m.njnt - 1; j >= 0; --j) out << "," << mj_id2name(&m, mjOBJ_JOINT, j);
    out << "\n0";
    for (int j = m.njnt - 1; j >= 0; --j) out << "," << j;
    out << "\n";
  }
  const CsvTable table = read_csv(file);
  const QposColumns columns = map_qpos_columns(m, table);
  for (int j = 0; j < m.njnt; ++j)
    EXPECT_EQ(table.rows[0][columns.qpos[static_cast<std::size_t>(m.jnt_qposadr[j])]], j) << mj_id2name(&m, mjOBJ_JOINT, j);
  {
    std::ofstream out(file);
    out << "t";
    for (int i = 0; i < m.nq; ++i) out << ",not_a_joint_" << i;
    out << "\n";
  }
  try {
    map_qpos_columns(m, read_csv(file));
    FAIL() << "expected wbtune::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(file.string()), HasSubstr("no column '")));
  }
}

TEST(SnapshotStrip, QposColumnsThatDoNotMatchTheModelAreReported) {
  Scene scene = load_scene();
  const fs::path file = fs::temp_directory_path() / "wbtune_report_short_qpos.csv";
  std::ofstream(file) << "t, a, b\n0, 1, 2\n";
  const CsvTable table = read_csv(file);
  try {
    map_qpos_columns(*scene.model, table);
    FAIL() << "expected wbtune::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(file.string()), HasSubstr("2 qpos columns"),
                                HasSubstr("nq = " + std::to_string(scene.model->nq))));
  }
  std::ofstream(file) << "t, mocap_floor_x\n0, 1\n";
  try {
    map_qpos_columns(*scene.model, read_csv(file));
    FAIL() << "expected wbtune::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("body 'floor'"));
  }
}

}  // namespace
}  // namespace wbtune::report
