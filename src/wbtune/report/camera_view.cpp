#include "wbtune/report/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbtune::report {

CameraView default_camera(const mjModel& model, const mjData& data) {
  // Box around the robot's geoms (each as its bounding sphere), so head and soles are in frame.
  std::array<double, 3> low{}, high{};
  low.fill(std::numeric_limits<double>::infinity());
  high.fill(-std::numeric_limits<double>::infinity());
  int robot_geoms = 0;
  for (int g = 0; g < model.ngeom; ++g) {
    const int body = model.geom_bodyid[g];
    if (body == 0 || model.body_mocapid[body] >= 0) continue;
    ++robot_geoms;
    for (int k = 0; k < 3; ++k) {
      low[k] = std::min(low[k], data.geom_xpos[3 * g + k] - model.geom_rbound[g]);
      high[k] = std::max(high[k], data.geom_xpos[3 * g + k] + model.geom_rbound[g]);
    }
  }
  CameraView view;
  if (robot_geoms == 0) return view;
  for (int k = 0; k < 3; ++k) view.lookat[k] = 0.5 * (low[k] + high[k]);
  const double size = std::max({high[0] - low[0], high[1] - low[1], high[2] - low[2]});
  const double half_fovy = 0.5 * model.vis.global.fovy * M_PI / 180.0;
  // 10 % margin; the frame's caption band takes some of the height too.
  view.distance = std::max(0.5, 0.5 * size / std::tan(half_fovy) * 1.1);
  return view;
}

CameraView with_settings(CameraView base, const CameraSettings& settings) {
  if (settings.lookat) base.lookat = *settings.lookat;
  if (settings.distance) base.distance = *settings.distance;
  if (settings.azimuth) base.azimuth = *settings.azimuth;
  if (settings.elevation) base.elevation = *settings.elevation;
  return base;
}

}  // namespace wbtune::report
