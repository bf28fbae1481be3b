#pragma once
// Snapshots of a trial without re-simulating: poses come from trial_NNNN_qpos.csv (the scene's
// full qpos per control step, plus optional mocap_<body>_x/_y/_z columns for moved mocap bodies
// such as the obstacle plate, which qpos does not carry).
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/offscreen_renderer.hpp"
#include "wbtune/report/png_image.hpp"
#include "wbtune/report/results_data.hpp"

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace wbtune::report {

// Which CSV column feeds which qpos entry / mocap coordinate.
struct QposColumns {
  std::size_t time = 0;
  std::vector<std::size_t> qpos;  // qpos[i] = column of qpos entry i (model.nq entries)
  struct MocapColumn {
    std::size_t column;
    int mocap_id;
    int axis;
  };
  std::vector<MocapColumn> mocap;
};

// Throws wbtune::Error naming the file when the columns do not match the model.
QposColumns map_qpos_columns(const mjModel& model, const CsvTable& table);

// Index of the row whose time is nearest to t.
std::size_t nearest_row(const CsvTable& table, const QposColumns& columns, double t);

// Sets data's qpos (and mocap positions) from one row and runs mj_forward.
void apply_row(const mjModel& model, mjData& data, const QposColumns& columns, const std::vector<double>& row);

// The view of every picture of a run (snapshots and movie): the scenario's camera keys over the
// view that frames the robot as it stands in `first_row` (camera_view.hpp). Leaves `data` at
// that row when it had to frame the robot.
CameraView run_camera(const CameraSettings& settings, const mjModel& model, mjData& data, const QposColumns& columns,
                      const std::vector<double>& first_row);

// One frame per time, side by side with a thin gap; `title` is written on the first frame and
// "t = ... s" (the time of the row shown) under each.
RgbImage render_snapshot_strip(OffscreenRenderer& renderer, const mjModel& model, mjData& data,
                               const CsvTable& table, const std::vector<double>& times, const CameraView& camera,
                               const std::string& title);

}  // namespace wbtune::report
