#include "wbtune/optim/run_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

std::vector<double> to_std(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// The omega components on the surrogate plot's axes: the scenario's, or the first two.
std::array<int, 2> surrogate_dims(const scenario::TrialRunner& runner, int dim) {
  const std::vector<int>& dims = runner.scenario().report.surrogate_dims;
  if (dims.size() != 2 || dims[0] < 0 || dims[1] < 0 || dims[0] >= dim || dims[1] >= dim || dims[0] == dims[1]) return {0, 1};
  return {dims[0], dims[1]};
}

}  // namespace

TrialRecordLog::TrialRecordLog(const std::string& dir, const std::vector<std::string>& kept_lines)
    : out_((fs::path(dir) / "trials.jsonl").string(), kept_lines) {}

void TrialRecordLog::append(const record::TrialRecord& trial) {
  out_.append(to_json(trial).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

void print_progress(std::ostream* out, const record::TrialRecord& t, const std::vector<std::string>& names) {
  if (!out) return;
  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << "trial " << std::setw(2) << t.trial << (t.replay ? " (replay)" : "");
  if (t.batch) line << "  batch " << *t.batch;
  line << "  omega [";
  for (std::size_t i = 0; i < t.omega.size(); ++i) line << (i ? ", " : "") << names[i] << "=" << t.omega[i];
  line << "]  cost " << t.cost.objective << "  success " << (t.success ? "yes" : "no ") << "  goal error "
       << std::setprecision(3) << t.goal_error_m.value_or(std::numeric_limits<double>::quiet_NaN()) << " m";
  line << "  confidence ";
  if (t.confidence)
    line << std::setprecision(1) << *t.confidence << " %";
  else
    line << "-";
  if (t.predicted_failure_probability) {
    line << "  risk " << std::setprecision(0) << 100.0 * *t.predicted_failure_probability << " %";
    if (t.safety_bound_met == false) line << " (none safe: least risky)";
  }
  line << std::setprecision(2) << "  " << t.rollout_wall_s + t.bo_update_s << " s";
  if (t.failure) line << "  [" << *t.failure << "]";
  *out << line.str() << std::endl;
}

std::optional<record::SurrogateRecord> surrogate_record(const optimizers::Optimizer& optimizer, const scenario::TrialRunner& runner,
                                                        const std::vector<record::TrialRecord>& trials, const Eigen::VectorXd& optimum) {
  const int dim = static_cast<int>(optimum.size());
  if (dim < 2) return std::nullopt;
  record::SurrogateRecord g;
  g.dims = surrogate_dims(runner, dim);
  const auto [dx, dy] = g.dims;
  const Eigen::VectorXd& lower = runner.bounds().lower;
  const Eigen::VectorXd& upper = runner.bounds().upper;
  constexpr int kSteps = 61;
  for (int i = 0; i < kSteps; ++i) {
    g.x.push_back(lower(dx) + (upper(dx) - lower(dx)) * i / (kSteps - 1));
    g.y.push_back(lower(dy) + (upper(dy) - lower(dy)) * i / (kSteps - 1));
  }
  Eigen::MatrixXd points = optimum.transpose().replicate(kSteps * kSteps, 1);
  for (int r = 0; r < kSteps; ++r)
    for (int c = 0; c < kSteps; ++c) {
      points(r * kSteps + c, dx) = g.x[static_cast<std::size_t>(c)];
      points(r * kSteps + c, dy) = g.y[static_cast<std::size_t>(r)];
    }
  Eigen::VectorXd mean, variance;
  if (!optimizer.predict(points, mean, variance)) return std::nullopt;
  const auto names = runner.variable_names();
  g.names = {names[static_cast<std::size_t>(dx)], names[static_cast<std::size_t>(dy)]};
  for (int r = 0; r < kSteps; ++r) {
    g.mean.emplace_back(mean.data() + r * kSteps, mean.data() + (r + 1) * kSteps);
    g.std.emplace_back();
    for (int c = 0; c < kSteps; ++c) g.std.back().push_back(std::sqrt(std::max(0.0, variance(r * kSteps + c))));
  }
  for (const record::TrialRecord& t : trials) {
    if (t.replay) continue;
    g.samples.push_back(t.omega);
    g.costs.push_back(t.cost.objective);
  }
  g.optimum = to_std(optimum);
  for (int i = 0; i < dim; ++i)
    if (i != dx && i != dy) g.slice_fixed[i] = optimum(i);
  return g;
}

record::RunSummary base_summary(const scenario::TrialRunner& runner) {
  const scenario::Scenario& s = runner.scenario();
  record::RunSummary summary;
  summary.scenario = s.name;
  summary.scenario_file = s.file;
  summary.scene_model = s.scene;
  summary.robot_model = s.robot_model;
  summary.robot_description = s.robot_description;
  summary.omega_names = runner.variable_names();
  summary.omega_units = runner.variable_units();
  summary.lower = to_std(runner.bounds().lower);
  summary.upper = to_std(runner.bounds().upper);
  summary.snapshot_times = s.report.snapshot_times;
  summary.camera = s.report.camera;
  return summary;
}

std::vector<std::string> input_files(const scenario::Scenario& s) {
  std::vector<std::string> files{s.file, s.robot_model, s.scene};
  if (!s.robot_description.empty()) files.push_back(s.robot_description);
  return files;
}

const record::TrialRecord& best_observed(const std::vector<record::TrialRecord>& trials) {
  const record::TrialRecord* best = &trials.front();
  for (const record::TrialRecord& t : trials)
    if ((t.success && !best->success) || (t.success == best->success && t.cost.objective < best->cost.objective))
      best = &t;
  return *best;
}

}  // namespace wbtune::optim
