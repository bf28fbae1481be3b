#pragma once
// Headless MuJoCo rendering: an OSMesa (software GL, no display needed) context plus the
// mjv_/mjr_ scene and context of one model, rendering into MuJoCo's off-screen buffer.
#include "wbtune/report/png_image.hpp"
#include "wbtune/report/results_data.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace wbtune::report {

class OffscreenRenderer {
 public:
  // `model` must outlive the renderer. Its off-screen buffer size (visual/global offwidth,
  // offheight) is raised to width x height when smaller. Throws wbtune::Error if no GL context.
  OffscreenRenderer(mjModel& model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` (after mj_forward) seen from `camera`; `top_left` and `bottom` are written
  // over the frame in MuJoCo's font ("" for none).
  RgbImage render(const mjData& data, const CameraView& camera, const std::string& top_left = "",
                  const std::string& bottom = "");

  // Spheres drawn into every later frame at world positions (e.g. a task's goal); none by default.
  struct Marker {
    std::array<double, 3> position{};
    double radius = 0.02;
    std::array<float, 4> rgba{0.1f, 0.9f, 0.2f, 0.8f};
  };
  void set_markers(std::vector<Marker> markers) { markers_ = std::move(markers); }

  // Visualisation options (geom groups, frames...) used by render().
  mjvOption& options() { return option_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct GlContext;
  mjModel& model_;
  int width_, height_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  std::vector<Marker> markers_;
};

}  // namespace wbtune::report
