#include "wbtune/scenario/trial_log.hpp"

#include "wbtune/common/trial_log_columns.hpp"

#include <limits>


namespace wbtune::scenario {

std::vector<std::string> qpos_names(const mjModel* m) {
  std::vector<std::string> names(static_cast<std::size_t>(m->nq));
  for (int j = 0; j < m->njnt; ++j) {
    const char* raw = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string name = raw ? raw : trial_log::unnamed_joint(j);
    const auto adr = static_cast<std::size_t>(m->jnt_qposadr[j]);
    const auto name_entries = [&](const auto& suffixes) {
      for (std::size_t k = 0; k < suffixes.size(); ++k) names[adr + k] = trial_log::qpos_column(name, suffixes[k]);
    };
    switch (m->jnt_type[j]) {
      case mjJNT_FREE: name_entries(trial_log::kFreeJointSuffixes); break;
      case mjJNT_BALL: name_entries(trial_log::kBallJointSuffixes); break;
      default: names[adr] = trial_log::qpos_column(name);
    }
  }
  return names;
}

TrialLog::TrialLog(const TrialLogFiles& files, const model::RobotModel& robot, const control::WholeBodyController& controller,
                   const mjModel& scene, const std::vector<std::unique_ptr<ActiveDisturbance>>& disturbances)
    : scene_(scene), disturbances_(disturbances) {
  if (!files.series_csv.empty()) {
    series_.emplace(files.series_csv, io::CheckedFile::Mode::Truncate);
    std::ostream& out = series_->stream();
    out << trial_log::kTime;
    for (auto c : trial_log::kReference) out << "," << c;
    for (auto c : trial_log::kActual) out << "," << c;
    out << "," << trial_log::kGoalError;
    for (const auto& joint : robot.actuated_joint_names()) out << "," << trial_log::torque_column(joint);
    for (const auto& task : controller.tasks()) out << "," << trial_log::task_error_column(task->name());
    out << "\n";
  }
  if (!files.executed_csv.empty()) {
    executed_.emplace(files.executed_csv, io::CheckedFile::Mode::Truncate);
    std::ostream& out = executed_->stream();
    out.precision(std::numeric_limits<double>::max_digits10);
    if (!files.trial_id.empty()) out << trial_log::kTrialIdComment << files.trial_id << "\n";
    out << trial_log::kTime;
    for (auto c : trial_log::kActual) out << "," << c;
    for (auto c : trial_log::kGoalActual) out << "," << c;
    for (const auto& joint : robot.actuated_joint_names()) out << "," << trial_log::torque_column(joint);
    out << "," << trial_log::kFell << "," << trial_log::kStopped << "," << trial_log::kDegraded;
    for (const auto& task : controller.tasks()) out << "," << trial_log::task_error_column(task->name());
    out << "\n";
  }
  if (!files.qpos_csv.empty()) {
    qpos_.emplace(files.qpos_csv, io::CheckedFile::Mode::Truncate);
    std::ostream& out = qpos_->stream();
    out << trial_log::kTime;
    for (const auto& name : qpos_names(&scene)) out << "," << name;
    for (const auto& d : disturbances)
      for (const auto& column : d->qpos_log_columns()) out << "," << column;
    out << "\n";
  }
}

void TrialLog::write_qpos(double t, const mjData& scene_data) {
  if (!qpos_) return;
  std::ostream& out = qpos_->stream();
  out << t;
  for (int i = 0; i < scene_.nq; ++i) out << "," << scene_data.qpos[i];
  extra_.clear();
  for (const auto& d : disturbances_) d->append_qpos_log_values(scene_data, extra_);
  for (double v : extra_) out << "," << v;
  out << "\n";
}

void TrialLog::write_step(double t, const Eigen::Vector3d& reference, const Eigen::Vector3d& actual, double goal_error,
                          const control::ControlOutput& control) {
  if (!series_) return;
  std::ostream& out = series_->stream();
  out << t << "," << reference(0) << "," << reference(1) << "," << reference(2) << "," << actual(0) << "," << actual(1) << ","
      << actual(2) << "," << goal_error;
  for (Eigen::Index i = 0; i < control.tau.size(); ++i) out << "," << control.tau(i);
  for (const auto& task : control.tasks) out << "," << task.error.norm();
  out << "\n";
}

void TrialLog::write_executed_step(double t, const Eigen::Vector3d& actual, const Eigen::Vector3d& goal_actual,
                                   const control::ControlOutput& control, bool fell) {
  if (!executed_) return;
  std::ostream& out = executed_->stream();
  out << t;
  for (int i = 0; i < 3; ++i) out << "," << actual(i);
  for (int i = 0; i < 3; ++i) out << "," << goal_actual(i);
  for (Eigen::Index i = 0; i < control.tau.size(); ++i) out << "," << control.tau(i);
  out << "," << (fell ? 1 : 0) << ",0," << (control.mode != control::ControlMode::Optimal ? 1 : 0);
  for (const auto& task : control.tasks) out << "," << task.error.norm();
  out << "\n";
}

bool TrialLog::failed() const {
  return (series_ && series_->failed()) || (qpos_ && qpos_->failed()) || (executed_ && executed_->failed());
}

void TrialLog::close() {
  if (series_) series_->close();
  if (qpos_) qpos_->close();
  if (executed_) executed_->close();
}

}  // namespace wbtune::scenario
