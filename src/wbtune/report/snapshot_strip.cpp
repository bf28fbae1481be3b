#include "wbtune/report/snapshot_strip.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/report/camera_view.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace wbtune::report {

namespace {

// The scene model's qpos column names, in qpos order (common/trial_log_columns.hpp).
std::vector<std::string> qpos_column_names(const mjModel& model) {
  std::vector<std::string> names(static_cast<std::size_t>(model.nq));
  for (int j = 0; j < model.njnt; ++j) {
    const char* raw = mj_id2name(&model, mjOBJ_JOINT, j);
    const std::string joint = raw ? raw : trial_log::unnamed_joint(j);
    const auto entry = [&](int k) -> std::string& { return names[static_cast<std::size_t>(model.jnt_qposadr[j] + k)]; };
    if (model.jnt_type[j] == mjJNT_FREE) {
      for (std::size_t k = 0; k < trial_log::kFreeJointSuffixes.size(); ++k)
        entry(static_cast<int>(k)) = trial_log::qpos_column(joint, trial_log::kFreeJointSuffixes[k]);
    } else if (model.jnt_type[j] == mjJNT_BALL) {
      for (std::size_t k = 0; k < trial_log::kBallJointSuffixes.size(); ++k)
        entry(static_cast<int>(k)) = trial_log::qpos_column(joint, trial_log::kBallJointSuffixes[k]);
    } else {
      entry(0) = trial_log::qpos_column(joint);
    }
  }
  return names;
}

// The column of each qpos entry, looked up by its name.
std::vector<std::size_t> qpos_columns_by_name(const mjModel& model, const CsvTable& table) {
  std::vector<std::size_t> columns;
  const std::vector<std::string> names = qpos_column_names(model);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::optional<std::size_t> c = table.find_column(names[i]);
    if (!c)
      throw Error(table.file.string() + ": no column '" + names[i] + "' for qpos entry " + std::to_string(i) +
                  " of the scene model (a pose log names its qpos columns after the model's joints)");
    columns.push_back(*c);
  }
  return columns;
}

}  // namespace

QposColumns map_qpos_columns(const mjModel& model, const CsvTable& table) {
  QposColumns columns;
  std::size_t qpos_count = 0;  // columns that are neither the time nor a mocap position
  columns.time = table.column(trial_log::kTime);
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (c == columns.time) continue;
    const std::string& name = table.columns[c];
    if (const std::optional<trial_log::MocapColumn> mocap = trial_log::parse_mocap_column(name)) {
      const int id = mj_name2id(&model, mjOBJ_BODY, mocap->body.c_str());
      if (id < 0)
        throw Error(table.file.string() + ": column '" + name + "' names body '" + mocap->body +
                    "', which the scene model does not have");
      if (model.body_mocapid[id] < 0)
        throw Error(table.file.string() + ": column '" + name + "' names body '" + mocap->body +
                    "', which is not a mocap body in the scene model");
      columns.mocap.push_back({c, model.body_mocapid[id], mocap->axis});
    } else {
      ++qpos_count;
    }
  }
  if (qpos_count != static_cast<std::size_t>(model.nq))
    throw Error(table.file.string() + ": " + std::to_string(qpos_count) + " qpos columns, but the scene model has nq = " +
                std::to_string(model.nq));
  columns.qpos = qpos_columns_by_name(model, table);
  if (table.rows.empty()) throw Error(table.file.string() + ": no data rows");
  return columns;
}

std::size_t nearest_row(const CsvTable& table, const QposColumns& columns, double t) {
  std::size_t best = 0;
  for (std::size_t r = 1; r < table.rows.size(); ++r)
    if (std::abs(table.rows[r][columns.time] - t) < std::abs(table.rows[best][columns.time] - t)) best = r;
  return best;
}

void apply_row(const mjModel& model, mjData& data, const QposColumns& columns, const std::vector<double>& row) {
  for (int i = 0; i < model.nq; ++i) data.qpos[i] = row[columns.qpos[static_cast<std::size_t>(i)]];
  for (const auto& m : columns.mocap) data.mocap_pos[3 * m.mocap_id + m.axis] = row[m.column];
  mj_forward(&model, &data);
}

CameraView run_camera(const CameraSettings& settings, const mjModel& model, mjData& data, const QposColumns& columns,
                      const std::vector<double>& first_row) {
  if (settings.complete()) return with_settings(CameraView{}, settings);
  apply_row(model, data, columns, first_row);
  return with_settings(default_camera(model, data), settings);
}

RgbImage render_snapshot_strip(OffscreenRenderer& renderer, const mjModel& model, mjData& data,
                               const CsvTable& table, const std::vector<double>& times, const CameraView& camera,
                               const std::string& title) {
  if (times.empty()) throw Error("no snapshot times given for " + table.file.string());
  const QposColumns columns = map_qpos_columns(model, table);
  const int gap = 4;
  const int n = static_cast<int>(times.size());
  RgbImage strip(n * renderer.width() + (n - 1) * gap, renderer.height(), 40);
  for (int k = 0; k < n; ++k) {
    const std::vector<double>& row = table.rows[nearest_row(table, columns, times[static_cast<std::size_t>(k)])];
    apply_row(model, data, columns, row);
    char label[64];
    std::snprintf(label, sizeof label, "t = %.2f s", row[columns.time]);
    strip.paste(renderer.render(data, camera, k == 0 ? title : "", label), k * (renderer.width() + gap), 0);
  }
  return strip;
}

}  // namespace wbtune::report
