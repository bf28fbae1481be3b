#pragma once
// Where the snapshot camera looks from when summary.json gives no "camera".
#include "wbtune/report/results_data.hpp"

#include <mujoco/mujoco.h>

namespace wbtune::report {

// Frames the robot (the geoms of every body except the world and mocap bodies, at the pose in
// `data`) from the front-left and slightly above, far enough that its largest extent fits the
// vertical field of view of the model's free camera.
CameraView default_camera(const mjModel& model, const mjData& data);

// `base` with every key the settings give replaced by the given value.
CameraView with_settings(CameraView base, const CameraSettings& settings);

}  // namespace wbtune::report
