#pragma once
// The two CSV time series of a trial, streamed as it runs (column names in
// common/trial_log_columns.hpp): per control step the scored task's reference and actual point,
// the goal error, every torque and every task's error norm; per control step the scene's qpos
// with the active disturbances' own columns (obstacle positions) for replay and rendering.
// Each file is checked as it is written (io::CheckedFile): a failed write ends the trial, and
// close() throws an Error naming the file and the reason.
#include "wbtune/control/whole_body_controller.hpp"
#include "wbtune/io/checked_file.hpp"
#include "wbtune/scenario/disturbance.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::scenario {

// Where to stream a trial's time series (empty = not written). The executed log is the form
// another program gives a trial back in (common/trial_log_columns.hpp), with trial_id on its
// first line: what `wbtune play-trial` writes when it plays the robot.
struct TrialLogFiles {
  std::string series_csv;
  std::string qpos_csv;
  std::string executed_csv;
  std::string trial_id;  // for executed_csv: its first line, when not empty
};

class TrialLog {
 public:
  // Opens the files named in `files` and writes their headers.
  TrialLog(const TrialLogFiles& files, const model::RobotModel& robot, const control::WholeBodyController& controller,
           const mjModel& scene, const std::vector<std::unique_ptr<ActiveDisturbance>>& disturbances);

  void write_qpos(double t, const mjData& scene_data);
  void write_step(double t, const Eigen::Vector3d& reference, const Eigen::Vector3d& actual, double goal_error,
                  const control::ControlOutput& control);
  // One row of the executed log: the scored and goal tasks' points, the torques, whether the
  // step fell or left the full QP, and every task's error norm.
  void write_executed_step(double t, const Eigen::Vector3d& actual, const Eigen::Vector3d& goal_actual,
                           const control::ControlOutput& control, bool fell);
  bool failed() const;  // a write went wrong: end the trial
  void close();         // throws Error naming the file and the reason

 private:
  std::optional<io::CheckedFile> series_, qpos_, executed_;
  const mjModel& scene_;
  const std::vector<std::unique_ptr<ActiveDisturbance>>& disturbances_;
  std::vector<double> extra_;  // scratch for the disturbances' qpos columns
};

// Column names of a scene's qpos (hinge/slide: joint name; free: name_x..name_qz; ball: name_qw..).
std::vector<std::string> qpos_names(const mjModel* m);

}  // namespace wbtune::scenario
