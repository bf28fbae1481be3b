#pragma once
// The snapshot camera a scenario gives (report.camera), as the scenario loader reads it and
// summary.json records it (run_summary.hpp); the keys it does not give come from the view that
// frames the robot (report/camera_view.hpp), so any of them may be absent.
#include <array>
#include <optional>

namespace wbtune::record {

struct CameraSettings {
  std::optional<std::array<double, 3>> lookat;
  std::optional<double> distance;  // > 0
  std::optional<double> azimuth;   // degrees
  std::optional<double> elevation; // degrees
  bool complete() const { return lookat && distance && azimuth && elevation; }
};

}  // namespace wbtune::record
