#include "wbtune/execution/executed_series.hpp"

#include "wbtune/common/trial_log_columns.hpp"

#include <algorithm>
#include <sstream>

namespace wbtune::execution {

namespace {

void write_header(std::ostream& out, const scenario::TrialReference& r, const std::vector<std::string>& task_errors) {
  out << trial_log::kTime;
  for (auto c : trial_log::kReference) out << "," << c;
  for (auto c : trial_log::kActual) out << "," << c;
  out << "," << trial_log::kGoalError;
  for (const auto& joint : r.torque_joints) out << "," << trial_log::torque_column(joint);
  for (const auto& column : task_errors) out << "," << column;
  out << "\n";
}

}  // namespace

std::string executed_series_csv(const scenario::TrialReference& r, const scenario::ExecutedTrial& log, int rows) {
  std::ostringstream out;
  write_header(out, r, log.task_error_columns);
  const scenario::DrivenReference& scored = r.scored();
  const int n = std::min(rows, static_cast<int>(log.steps.size()));
  for (int k = 0; k < n; ++k) {
    const scenario::ExecutedStep& s = log.steps[static_cast<std::size_t>(k)];
    const Eigen::VectorXd reference = scored.sample(s.t).position;
    out << s.t;
    for (int i = 0; i < 3; ++i) out << "," << reference(i);
    for (int i = 0; i < 3; ++i) out << "," << s.actual(i);
    out << "," << scenario::goal_distance(r.geometry, s.goal_actual);
    for (Eigen::Index i = 0; i < s.tau.size(); ++i) out << "," << s.tau(i);
    for (Eigen::Index c = 0; c < log.task_errors.cols(); ++c) out << "," << log.task_errors(k, c);
    out << "\n";
  }
  return out.str();
}

std::string empty_series_csv(const scenario::TrialReference& reference) {
  std::ostringstream out;
  write_header(out, reference, {});
  return out.str();
}

}  // namespace wbtune::execution
