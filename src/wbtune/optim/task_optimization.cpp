#include "wbtune/optim/task_optimization.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/optim/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::vector<double> to_std(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

void prepare_dir(const std::string& dir) {
  if (dir.empty()) throw Error("no output directory given (--out DIR)");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw Error(dir + ": cannot create the output directory (" + ec.message() + ")");
  const fs::path probe = fs::path(dir) / ".wbtune-write-test";
  std::ofstream test(probe);
  if (!test) throw Error(dir + ": the output directory is not writable");
  test.close();
  fs::remove(probe, ec);
}

std::string trial_stem(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "trial_%04d", index);
  return (fs::path(dir) / name).string();
}

// Appends one line per trial and flushes it, so a killed run loses at most the trial under way.
class TrialLog {
 public:
  explicit TrialLog(const std::string& dir) : path_((fs::path(dir) / "trials.jsonl").string()), out_(path_, std::ios::trunc) {
    if (!out_) throw Error(path_ + ": cannot write");
  }
  void append(const nlohmann::json& line) {
    out_ << line.dump() << "\n";
    out_.flush();
    if (!out_) throw Error(path_ + ": write failed");
  }

 private:
  std::string path_;
  std::ofstream out_;
};

struct ScoredTrial {
  int index = 0;
  scenario::TrialOutcome outcome;
  cost::TrialCost cost;
  double objective = 0.0;  // what the optimiser sees: normalised j_T, raised for failed trials
  std::optional<double> confidence;
  double bo_update_s = 0.0;
  bool replay = false;
};

nlohmann::json trial_json(const ScoredTrial& t, const std::vector<std::string>& names) {
  nlohmann::json j;
  j["trial"] = t.index;
  j["omega"] = to_std(t.outcome.omega);
  j["omega_names"] = names;
  j["cost"] = {{"tracking", t.cost.tracking}, {"goal", t.cost.goal},     {"energy", t.cost.energy},
               {"j_T", t.cost.total},         {"j_T_normalised", t.cost.normalised}, {"objective", t.objective}};
  j["success"] = t.outcome.success;
  j["goal_error_m"] = t.outcome.goal_error;
  j["fell"] = t.outcome.fell;
  j["failure"] = t.outcome.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.outcome.failure);
  j["degraded_control_steps"] = t.outcome.degraded_steps;
  j["sim_s"] = t.outcome.sim_time;
  j["rollout_wall_s"] = t.outcome.wall_time;
  j["bo_update_s"] = t.bo_update_s;
  j["confidence"] = t.confidence ? nlohmann::json(*t.confidence) : nlohmann::json(nullptr);
  j["replay"] = t.replay;
  return j;
}

void print_progress(std::ostream* out, const ScoredTrial& t, const std::vector<std::string>& names) {
  if (!out) return;
  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << "trial " << std::setw(2) << t.index << (t.replay ? " (replay)" : "") << "  omega [";
  for (Eigen::Index i = 0; i < t.outcome.omega.size(); ++i)
    line << (i ? ", " : "") << names[static_cast<std::size_t>(i)] << "=" << t.outcome.omega(i);
  line << "]  cost " << t.objective << "  success " << (t.outcome.success ? "yes" : "no ") << "  goal error "
       << std::setprecision(3) << t.outcome.goal_error << " m";
  line << "  confidence ";
  if (t.confidence)
    line << std::setprecision(1) << *t.confidence << " %";
  else
    line << "-";
  line << std::setprecision(2) << "  " << t.outcome.wall_time + t.bo_update_s << " s";
  if (!t.outcome.failure.empty()) line << "  [" << t.outcome.failure << "]";
  *out << line.str() << std::endl;
}

// Scores a trial; failed rollouts (fall, instability) get at least the scenario's failure cost.
ScoredTrial score(int index, scenario::TrialOutcome outcome, cost::CostNormaliser& normaliser, double failure_cost) {
  ScoredTrial t;
  t.index = index;
  t.cost = normaliser.score(outcome.sums);
  t.objective = t.cost.normalised;
  if (!outcome.failure.empty()) t.objective = std::max(t.objective, failure_cost);
  t.outcome = std::move(outcome);
  return t;
}

nlohmann::json surrogate_json(const Optimizer& optimizer, const scenario::TrialRunner& runner,
                              const std::vector<ScoredTrial>& trials, const Eigen::VectorXd& optimum) {
  const int dim = static_cast<int>(optimum.size());
  if (dim < 2) return nullptr;
  std::vector<int> dims = runner.scenario().report.surrogate_dims;
  if (dims.size() != 2 || dims[0] < 0 || dims[1] < 0 || dims[0] >= dim || dims[1] >= dim || dims[0] == dims[1]) dims = {0, 1};
  const Eigen::VectorXd& lower = runner.bounds().lower;
  const Eigen::VectorXd& upper = runner.bounds().upper;
  constexpr int kSteps = 61;
  Eigen::MatrixXd points(kSteps * kSteps, dim);
  std::vector<double> xs(kSteps), ys(kSteps);
  for (int i = 0; i < kSteps; ++i) {
    xs[static_cast<std::size_t>(i)] = lower(dims[0]) + (upper(dims[0]) - lower(dims[0])) * i / (kSteps - 1);
    ys[static_cast<std::size_t>(i)] = lower(dims[1]) + (upper(dims[1]) - lower(dims[1])) * i / (kSteps - 1);
  }
  for (int r = 0; r < kSteps; ++r)
    for (int c = 0; c < kSteps; ++c) {
      Eigen::RowVectorXd p = optimum.transpose();
      p(dims[0]) = xs[static_cast<std::size_t>(c)];
      p(dims[1]) = ys[static_cast<std::size_t>(r)];
      points.row(r * kSteps + c) = p;
    }
  Eigen::VectorXd mean, variance;
  if (!optimizer.predict(points, mean, variance)) return nullptr;
  nlohmann::json j;
  j["dims"] = dims;
  const auto names = runner.variable_names();
  j["names"] = {names[static_cast<std::size_t>(dims[0])], names[static_cast<std::size_t>(dims[1])]};
  j["x"] = xs;
  j["y"] = ys;
  nlohmann::json mean_rows = nlohmann::json::array(), std_rows = nlohmann::json::array();
  for (int r = 0; r < kSteps; ++r) {
    std::vector<double> m(kSteps), s(kSteps);
    for (int c = 0; c < kSteps; ++c) {
      m[static_cast<std::size_t>(c)] = mean(r * kSteps + c);
      s[static_cast<std::size_t>(c)] = std::sqrt(std::max(0.0, variance(r * kSteps + c)));
    }
    mean_rows.push_back(m);
    std_rows.push_back(s);
  }
  j["mean"] = mean_rows;
  j["std"] = std_rows;
  nlohmann::json samples = nlohmann::json::array(), costs = nlohmann::json::array();
  for (const ScoredTrial& t : trials) {
    if (t.replay) continue;
    samples.push_back(to_std(t.outcome.omega));
    costs.push_back(t.objective);
  }
  j["samples"] = samples;
  j["costs"] = costs;
  j["optimum"] = to_std(optimum);
  if (dim > 2) {
    nlohmann::json fixed = nlohmann::json::object();
    for (int i = 0; i < dim; ++i)
      if (i != dims[0] && i != dims[1]) fixed[std::to_string(i)] = optimum(i);
    j["slice"] = {{"fixed", fixed}};
  } else {
    j["slice"] = nullptr;
  }
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw Error(path + ": cannot write");
    out << std::setw(2) << j << "\n";
  }
  fs::rename(tmp, path);  // a reader never sees a half-written file
}

nlohmann::json outcome_json(const ScoredTrial& t) {
  return {{"trial", t.index},
          {"success", t.outcome.success},
          {"goal_error_m", t.outcome.goal_error},
          {"omega", to_std(t.outcome.omega)},
          {"cost", t.objective},
          {"fell", t.outcome.fell}};
}

nlohmann::json base_summary(const scenario::TrialRunner& runner) {
  const scenario::Scenario& s = runner.scenario();
  nlohmann::json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file;
  j["scene_model"] = s.scene;
  j["omega_names"] = runner.variable_names();
  j["omega_units"] = runner.variable_units();
  j["bounds"] = {{"lower", to_std(runner.bounds().lower)}, {"upper", to_std(runner.bounds().upper)}};
  j["snapshot_times"] = s.report.snapshot_times;
  j["camera"] = s.report.camera;
  return j;
}

ScoredTrial run_logged(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index, const std::string& dir,
                       cost::CostNormaliser& normaliser) {
  const std::string stem = trial_stem(dir, index);
  scenario::TrialOutcome outcome = runner.run(omega, {stem + ".csv", stem + "_qpos.csv"});
  return score(index, std::move(outcome), normaliser, runner.scenario().termination.failure_cost);
}

}  // namespace

nlohmann::json optimize_task(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options) {
  const auto wall_start = Clock::now();
  const scenario::Scenario& s = runner.scenario();
  prepare_dir(options.out_dir);
  TrialLog log(options.out_dir);
  const std::vector<std::string> names = runner.variable_names();

  OptimizerRequest request;
  request.kind = options.optimizer.value_or(s.optimisation.optimizer);
  request.preset = options.preset.value_or(s.optimisation.preset);
  request.bo_overrides = s.optimisation.bo_overrides;
  request.lower = runner.bounds().lower;
  request.upper = runner.bounds().upper;
  request.grid_steps = runner.grid_steps();
  request.default_point = runner.default_omega();
  request.seed = options.seed.value_or(s.optimisation.seed);
  const int max_trials = options.max_trials.value_or(s.optimisation.max_trials);
  if (max_trials < 1) throw Error("--max-trials must be >= 1, got " + std::to_string(max_trials));
  std::unique_ptr<Optimizer> optimizer = make_optimizer(request);

  cost::CostNormaliser normaliser(s.cost);
  std::vector<ScoredTrial> trials;
  double sim_seconds = 0.0, rollout_seconds = 0.0;
  const auto record = [&](ScoredTrial t) {
    sim_seconds += t.outcome.sim_time;
    rollout_seconds += t.outcome.wall_time;
    log.append(trial_json(t, names));
    print_progress(options.progress, t, names);
    trials.push_back(std::move(t));
  };

  // Algorithm 1, lines 1-3: the nominal trial.
  record(run_logged(runner, runner.default_omega(), 0, options.out_dir, normaliser));
  std::optional<int> trials_to_success;
  std::string stop_reason;
  if (trials.front().outcome.success) {
    trials_to_success = 0;
    stop_reason = "the nominal trial succeeded: nothing to optimise";
  } else {
    // Lines 6-12: update the optimiser, ask for omega*, execute it, score it.
    optimizer->observe(trials.front().outcome.omega, trials.front().objective);
    for (int i = 1; i <= max_trials; ++i) {
      const auto update_start = Clock::now();
      const Eigen::VectorXd omega = optimizer->suggest();
      const double update_s = seconds_since(update_start);
      const std::optional<double> confidence = optimizer->confidence();
      ScoredTrial t = run_logged(runner, omega, i, options.out_dir, normaliser);
      t.bo_update_s = update_s;
      t.confidence = confidence;
      optimizer->observe(omega, t.objective);
      if (t.outcome.success && !trials_to_success) trials_to_success = i;
      record(std::move(t));
      stop_reason = optimizer->stop_reason();
      if (!stop_reason.empty()) break;
    }
    if (stop_reason.empty()) stop_reason = "reached the maximum of " + std::to_string(max_trials) + " trials";
  }

  // Settle on the recommendation; replay it unless that exact omega already ran.
  const ScoredTrial* optimized = &trials.front();
  if (!trials.front().outcome.success) {
    const Eigen::VectorXd best = optimizer->recommendation();
    const auto same = std::find_if(trials.begin(), trials.end(),
                                   [&](const ScoredTrial& t) { return (t.outcome.omega - best).cwiseAbs().maxCoeff() < 1e-12; });
    if (same != trials.end()) {
      optimized = &*same;
    } else {
      ScoredTrial replay = run_logged(runner, best, static_cast<int>(trials.size()), options.out_dir, normaliser);
      replay.replay = true;
      record(std::move(replay));
      optimized = &trials.back();
    }
  }

  nlohmann::json summary = base_summary(runner);
  summary["preset"] = request.kind == "bo" ? request.preset : "";
  summary["optimizer"] = optimizer->name();
  summary["seed"] = request.seed;
  summary["nominal"] = outcome_json(trials.front());
  summary["optimized"] = outcome_json(*optimized);
  summary["trials"] = static_cast<int>(std::count_if(trials.begin(), trials.end(), [](const ScoredTrial& t) { return !t.replay; }));
  summary["trials_to_success"] = trials_to_success ? nlohmann::json(*trials_to_success) : nlohmann::json(nullptr);
  const std::optional<double> confidence = optimizer->confidence();
  summary["confidence"] = confidence ? nlohmann::json(*confidence) : nlohmann::json(nullptr);
  summary["converged"] = stop_reason.find("confidence") != std::string::npos || trials.front().outcome.success;
  summary["stop_reason"] = stop_reason;
  summary["sim_s"] = sim_seconds;
  summary["rollout_wall_s"] = rollout_seconds;
  summary["rollout_realtime_factor"] = rollout_seconds > 0 ? sim_seconds / rollout_seconds : 0.0;
  summary["cost_scalings"] = {{"first_trial_max_energy", normaliser.scalings().first_trial_max_energy},
                              {"first_trial_total", normaliser.scalings().first_trial_total}};
  if (!trials.front().outcome.success) {
    const nlohmann::json surrogate = surrogate_json(*optimizer, runner, trials, optimized->outcome.omega);
    if (!surrogate.is_null()) write_json((fs::path(options.out_dir) / "surrogate.json").string(), surrogate);
  }
  summary["wall_s"] = seconds_since(wall_start);
  write_json((fs::path(options.out_dir) / "summary.json").string(), summary);
  return summary;
}

nlohmann::json rollout_task(const scenario::TrialRunner& runner, const std::optional<Eigen::VectorXd>& omega,
                            const std::string& out_dir, std::ostream* progress) {
  const auto wall_start = Clock::now();
  prepare_dir(out_dir);
  TrialLog log(out_dir);
  const std::vector<std::string> names = runner.variable_names();
  cost::CostNormaliser normaliser(runner.scenario().cost);
  const ScoredTrial t = run_logged(runner, omega.value_or(runner.default_omega()), 0, out_dir, normaliser);
  log.append(trial_json(t, names));
  print_progress(progress, t, names);
  nlohmann::json summary = base_summary(runner);
  summary["preset"] = "";
  summary["optimizer"] = "rollout";
  summary["nominal"] = outcome_json(t);
  summary["optimized"] = outcome_json(t);
  summary["trials"] = 1;
  summary["trials_to_success"] = t.outcome.success ? nlohmann::json(0) : nlohmann::json(nullptr);
  summary["confidence"] = nullptr;
  summary["converged"] = false;
  summary["sim_s"] = t.outcome.sim_time;
  summary["rollout_wall_s"] = t.outcome.wall_time;
  summary["rollout_realtime_factor"] = t.outcome.wall_time > 0 ? t.outcome.sim_time / t.outcome.wall_time : 0.0;
  summary["wall_s"] = seconds_since(wall_start);
  write_json((fs::path(out_dir) / "summary.json").string(), summary);
  return summary;
}

}  // namespace wbtune::optim
