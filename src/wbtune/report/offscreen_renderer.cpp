#include "wbtune/report/offscreen_renderer.hpp"

#include "wbtune/common/error.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <vector>

// LeakSanitizer (WBTUNE_SANITIZE builds) would report what Mesa keeps allocated for the life of
// the process after OSMesaDestroyContext; those are not wbtune's. Unused in normal builds.
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa\nleak:libgallium\nleak:libLLVM\nleak:libglapi\n";
}

namespace wbtune::report {

struct OffscreenRenderer::GlContext {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window;  // OSMesa's default framebuffer; MuJoCo draws to its own FBO
};

OffscreenRenderer::OffscreenRenderer(mjModel& model, int width, int height)
    : model_(model), width_(width), height_(height), gl_(std::make_unique<GlContext>()) {
  if (width < 16 || height < 16 || width > 4096 || height > 4096)
    throw Error("snapshot frame size must be within 16..4096 pixels, got " + std::to_string(width) + " x " +
                std::to_string(height));
  gl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->context) throw Error("cannot create an OSMesa off-screen GL context (is libosmesa6 installed?)");
  gl_->window.assign(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  if (!OSMesaMakeCurrent(gl_->context, gl_->window.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(gl_->context);
    throw Error("cannot make the OSMesa off-screen GL context current");
  }
  model_.vis.global.offwidth = std::max(model_.vis.global.offwidth, width);
  model_.vis.global.offheight = std::max(model_.vis.global.offheight, height);
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(&model_, &scene_, 4000);
  // Captions stay readable without overflowing narrow frames.
  mjr_makeContext(&model_, &context_, width >= 600 ? mjFONTSCALE_200 : width >= 300 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    OSMesaDestroyContext(gl_->context);
    throw Error("MuJoCo could not set up its off-screen framebuffer in the OSMesa context");
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  OSMesaMakeCurrent(gl_->context, gl_->window.data(), GL_UNSIGNED_BYTE, width_, height_);
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  OSMesaDestroyContext(gl_->context);
}

RgbImage OffscreenRenderer::render(const mjData& data, const CameraView& view, const std::string& top_left,
                                   const std::string& bottom) {
  // Another renderer may have made its own context current since.
  if (!OSMesaMakeCurrent(gl_->context, gl_->window.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw Error("cannot make the OSMesa off-screen GL context current");
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) camera.lookat[k] = view.lookat[k];
  camera.distance = view.distance;
  camera.azimuth = view.azimuth;
  camera.elevation = view.elevation;
  // mjv_updateScene takes non-const pointers but only reads model and data here.
  mjv_updateScene(&model_, const_cast<mjData*>(&data), &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  for (const Marker& marker : markers_) {
    if (scene_.ngeom >= scene_.maxgeom) break;
    const mjtNum size[3] = {marker.radius, marker.radius, marker.radius};
    mjv_initGeom(&scene_.geoms[scene_.ngeom++], mjGEOM_SPHERE, size, marker.position.data(), nullptr, marker.rgba.data());
  }
  const mjrRect viewport{0, 0, width_, height_};
  // The bottom caption gets a band of its own under the scene, so it never hides the feet.
  const int band = bottom.empty() ? 0 : std::min(height_ / 3, context_.charHeightBig + 12);
  const mjrRect scene_viewport{0, band, width_, height_ - band};
  mjr_render(scene_viewport, &scene_, &context_);
  if (!top_left.empty()) mjr_overlay(mjFONT_BIG, mjGRID_TOPLEFT, scene_viewport, top_left.c_str(), nullptr, &context_);
  if (band > 0) {
    const mjrRect band_viewport{0, 0, width_, band};
    mjr_rectangle(band_viewport, 0.1f, 0.1f, 0.1f, 1.0f);
    mjr_overlay(mjFONT_BIG, mjGRID_BOTTOMLEFT, band_viewport, bottom.c_str(), nullptr, &context_);
  }

  std::vector<unsigned char> bottom_up(3 * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &context_);
  RgbImage image(width_, height_);
  const std::size_t row = 3 * static_cast<std::size_t>(width_);
  for (int y = 0; y < height_; ++y)  // GL rows start at the bottom
    std::memcpy(image.at(0, y), &bottom_up[row * static_cast<std::size_t>(height_ - 1 - y)], row);
  return image;
}

}  // namespace wbtune::report
