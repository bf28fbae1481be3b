#pragma once
// A realistic synthetic results directory for the obstacle-avoidance scenario, as the
// optimisation command writes it: the right hand of models/scene_obstacle.xml rises 25 cm;
// the plate appears 12 cm above the hand's start at t = 1 s. Poses come from moving the
// right shoulder and elbow, the task point from MuJoCo's forward kinematics of those poses.
#include <filesystem>
#include <string>

namespace wbtune::report::testing {

struct FixtureOptions {
  int omega_dims = 2;        // 2: [z', t']; 4 adds two more components and a slice
  bool surrogate = true;
  bool qpos = true;
  bool trial_csv = true;
  bool half_written_last_line = false;
};

std::filesystem::path scene_model_path();

// A fresh directory under the system temp folder named after `name`.
std::filesystem::path make_results_dir(const std::string& name, const FixtureOptions& options = {});

}  // namespace wbtune::report::testing
