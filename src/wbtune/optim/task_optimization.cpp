#include "wbtune/optim/task_optimization.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/optim/optimizer.hpp"
#include "wbtune/optim/trial_score.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> stop_flag{false};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::vector<double> to_std(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

void prepare_dir(const std::string& dir) {
  if (dir.empty()) throw Error("no output directory given (--out DIR)");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec))
    throw Error("--out " + dir + ": cannot create the output directory (" + (ec ? ec.message() : "not a directory") + ")");
  const fs::path probe = fs::path(dir) / ".wbtune-write-test";
  std::ofstream test(probe);
  if (!test) throw Error("--out " + dir + ": the output directory is not writable");
  test.close();
  fs::remove(probe, ec);
}

std::string trial_stem(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "trial_%04d", index);
  return (fs::path(dir) / name).string();
}

// Appends one line per trial and flushes it, so a killed run loses at most the trial under way.
// Opened for a resumed run, it first rewrites the lines that were read back intact.
class TrialLog {
 public:
  TrialLog(const std::string& dir, const std::vector<std::string>& kept_lines = {})
      : path_((fs::path(dir) / "trials.jsonl").string()), out_(path_, std::ios::trunc) {
    if (!out_) throw Error(path_ + ": cannot write");
    for (const std::string& line : kept_lines) out_ << line << "\n";
    out_.flush();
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
  // Of the scored task; null for a trial that ended before its first control step.
  j["closest_goal_error_m"] = t.outcome.sums.steps > 0 ? nlohmann::json(std::sqrt(t.outcome.sums.min_goal_error_sq))
                                                       : nlohmann::json(nullptr);
  j["goal_m"] = to_std(t.outcome.goal);
  j["fell"] = t.outcome.fell;
  j["failure"] = t.outcome.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.outcome.failure);
  j["degraded_control_steps"] = t.outcome.degraded_steps;
  j["sim_s"] = t.outcome.sim_time;
  j["rollout_wall_s"] = t.outcome.wall_time;
  j["bo_update_s"] = t.bo_update_s;
  j["confidence"] = t.confidence ? nlohmann::json(*t.confidence) : nlohmann::json(nullptr);
  j["replay"] = t.replay;
  j["cost_scalings"] = {{"first_trial_max_energy", t.cost.scalings.first_trial_max_energy},
                        {"first_trial_total", t.cost.scalings.first_trial_total}};
  return j;
}

// A number of a trials.jsonl line; JSON has no NaN or infinity, so those were written as null.
double number_or_nan(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

// A finished trial read back from its trials.jsonl line (for --resume).
ScoredTrial trial_from_json(const nlohmann::json& j) {
  ScoredTrial t;
  t.index = j.at("trial").get<int>();
  const std::vector<double> omega = j.at("omega").get<std::vector<double>>();
  t.outcome.omega = Eigen::Map<const Eigen::VectorXd>(omega.data(), static_cast<Eigen::Index>(omega.size()));
  const nlohmann::json& c = j.at("cost");
  t.cost.tracking = number_or_nan(c.at("tracking"));
  t.cost.goal = number_or_nan(c.at("goal"));
  t.cost.energy = number_or_nan(c.at("energy"));
  t.cost.total = number_or_nan(c.at("j_T"));
  t.cost.normalised = number_or_nan(c.at("j_T_normalised"));
  t.objective = number_or_nan(c.at("objective"));
  t.cost.scalings.first_trial_max_energy = number_or_nan(j.at("cost_scalings").at("first_trial_max_energy"));
  t.cost.scalings.first_trial_total = number_or_nan(j.at("cost_scalings").at("first_trial_total"));
  t.outcome.success = j.at("success").get<bool>();
  t.outcome.goal_error = number_or_nan(j.at("goal_error_m"));
  if (j.contains("closest_goal_error_m")) {  // absent in logs written before it was logged
    const double closest = number_or_nan(j.at("closest_goal_error_m"));
    t.outcome.sums.min_goal_error_sq = closest * closest;
  }
  if (j.contains("goal_m")) {  // absent in logs written before it was logged
    const std::vector<double> goal = j.at("goal_m").get<std::vector<double>>();
    if (goal.size() == 3) t.outcome.goal = Eigen::Vector3d(goal[0], goal[1], goal[2]);
  }
  t.outcome.fell = j.at("fell").get<bool>();
  t.outcome.failure = j.at("failure").is_null() ? "" : j.at("failure").get<std::string>();
  t.outcome.degraded_steps = j.at("degraded_control_steps").get<int>();
  t.outcome.sim_time = j.at("sim_s").get<double>();
  t.outcome.wall_time = j.at("rollout_wall_s").get<double>();
  t.bo_update_s = j.at("bo_update_s").get<double>();
  if (!j.at("confidence").is_null()) t.confidence = j.at("confidence").get<double>();
  t.replay = j.at("replay").get<bool>();
  return t;
}

struct FinishedTrials {
  std::vector<ScoredTrial> trials;
  std::vector<std::string> lines;  // as read, to be written back
};

// Reads back trials.jsonl. The last line may be half-written (the run was killed while writing
// it): it is dropped. Any other unreadable line means a corrupt log: an Error naming the line.
FinishedTrials read_finished_trials(const std::string& dir, std::ostream* progress) {
  const std::string path = (fs::path(dir) / "trials.jsonl").string();
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the log of the run to resume");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  FinishedTrials done;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      ScoredTrial t = trial_from_json(nlohmann::json::parse(lines[i]));
      if (t.index != static_cast<int>(i))
        throw Error(path + ":" + std::to_string(i + 1) + ": trial " + std::to_string(t.index) + " where trial " +
                    std::to_string(i) + " was expected");
      done.trials.push_back(std::move(t));
      done.lines.push_back(lines[i]);
    } catch (const nlohmann::json::exception& e) {
      if (i + 1 == lines.size()) {
        if (progress) *progress << "resume: dropped the half-written last line " << i + 1 << " of " << path << std::endl;
        break;
      }
      throw Error(path + ":" + std::to_string(i + 1) + ": not a complete trial record (" + e.what() + ")");
    }
  }
  return done;
}

// What a run was started with; a resumed run must match it.
nlohmann::json run_identity(const scenario::TrialRunner& runner, const OptimizerRequest& request) {
  return {{"scenario_file", runner.scenario().file},
          {"optimizer", request.kind},
          {"preset", request.preset},
          {"seed", request.seed},
          {"omega_names", runner.variable_names()}};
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

ScoredTrial score(int index, scenario::TrialOutcome outcome, cost::CostNormaliser& normaliser, double failure_cost) {
  ScoredTrial t;
  t.index = index;
  const TrialScore s = score_trial(outcome, normaliser, failure_cost);
  t.cost = s.cost;
  t.objective = s.objective;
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
                       cost::CostNormaliser& normaliser, const TaskOptimizationOptions* options = nullptr) {
  const std::string stem = trial_stem(dir, index);
  const scenario::FaultInjection fault =
      options && options->inject_fault ? options->inject_fault(index) : scenario::FaultInjection{};
  scenario::TrialOutcome outcome = runner.run(omega, {stem + ".csv", stem + "_qpos.csv"}, fault);
  return score(index, std::move(outcome), normaliser, runner.scenario().termination.failure_cost);
}

}  // namespace

nlohmann::json optimize_task(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options) {
  const auto wall_start = Clock::now();
  const scenario::Scenario& s = runner.scenario();
  if (options.resume) {
    std::error_code ec;
    if (!fs::is_directory(options.out_dir, ec))
      throw Error("--resume: " + options.out_dir + " is not a directory of a run (nothing to resume)");
  }
  prepare_dir(options.out_dir);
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

  // A resumed run replays its finished trials instead of running them again.
  const std::string run_file = (fs::path(options.out_dir) / "run.json").string();
  const nlohmann::json identity = run_identity(runner, request);
  FinishedTrials finished;
  if (options.resume) {
    std::ifstream in(run_file);
    if (!in) throw Error(run_file + ": not found: " + options.out_dir + " holds no run to resume");
    nlohmann::json started;
    try {
      started = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw Error(run_file + ": unreadable (" + e.what() + ")");
    }
    for (const auto& [key, value] : identity.items())
      if (started.value(key, nlohmann::json()) != value)
        throw Error(run_file + ": the run was started with " + key + " = " + started.value(key, nlohmann::json()).dump() +
                    ", this command gives " + value.dump());
    finished = read_finished_trials(options.out_dir, options.progress);
    if (static_cast<int>(finished.trials.size()) > max_trials + 2)
      throw Error(options.out_dir + ": the log holds " + std::to_string(finished.trials.size()) +
                  " trials, more than --max-trials " + std::to_string(max_trials) + " allows");
  } else {
    write_json(run_file, identity);
  }
  TrialLog log(options.out_dir, finished.lines);

  cost::CostNormaliser normaliser(s.cost);
  std::vector<ScoredTrial> trials;
  double sim_seconds = 0.0, rollout_seconds = 0.0;
  const auto keep = [&](ScoredTrial t) {
    sim_seconds += t.outcome.sim_time;
    rollout_seconds += t.outcome.wall_time;
    trials.push_back(std::move(t));
  };
  const auto record = [&](ScoredTrial t) {
    const nlohmann::json line = trial_json(t, names);
    log.append(line);
    print_progress(options.progress, t, names);
    keep(std::move(t));
    if (options.on_trial) options.on_trial(line);
  };
  // Trial i from the log when it is there, else run (and log) it.
  const auto trial = [&](const Eigen::VectorXd& omega, int i) -> std::optional<ScoredTrial> {
    if (i >= static_cast<int>(finished.trials.size())) return std::nullopt;
    ScoredTrial t = finished.trials[static_cast<std::size_t>(i)];
    if ((t.outcome.omega - omega).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + omega.cwiseAbs().maxCoeff()))
      throw Error(options.out_dir + "/trials.jsonl: trial " + std::to_string(i) +
                  " does not match what the optimiser proposes now; was the run made with another build or scenario?");
    return t;
  };

  // Algorithm 1, lines 1-3: the nominal trial.
  if (std::optional<ScoredTrial> nominal = trial(runner.default_omega(), 0)) {
    normaliser.restore(nominal->cost.scalings);
    keep(std::move(*nominal));
  } else {
    record(run_logged(runner, runner.default_omega(), 0, options.out_dir, normaliser, &options));
  }
  std::optional<int> trials_to_success;
  std::string stop_reason;
  bool interrupted = false;
  if (trials.front().outcome.success) {
    trials_to_success = 0;
    stop_reason = "the nominal trial succeeded: nothing to optimise";
  } else {
    // Lines 6-12: update the optimiser, ask for omega*, execute it, score it.
    optimizer->observe(trials.front().outcome.omega, trials.front().objective);
    for (int i = 1; i <= max_trials; ++i) {
      if (stop_requested()) {
        interrupted = true;
        stop_reason = "interrupted after trial " + std::to_string(i - 1) + " (continue with --resume)";
        break;
      }
      const auto update_start = Clock::now();
      const Eigen::VectorXd omega = optimizer->suggest();
      const double update_s = seconds_since(update_start);
      const std::optional<double> confidence = optimizer->confidence();
      if (std::optional<ScoredTrial> logged = trial(omega, i)) {
        optimizer->observe(logged->outcome.omega, logged->objective);
        if (logged->outcome.success && !trials_to_success) trials_to_success = i;
        keep(std::move(*logged));
      } else {
        ScoredTrial t = run_logged(runner, omega, i, options.out_dir, normaliser, &options);
        t.bo_update_s = update_s;
        t.confidence = confidence;
        optimizer->observe(omega, t.objective);
        if (t.outcome.success && !trials_to_success) trials_to_success = i;
        record(std::move(t));
      }
      stop_reason = optimizer->stop_reason();
      if (!stop_reason.empty()) break;
    }
    if (stop_reason.empty()) stop_reason = "reached the maximum of " + std::to_string(max_trials) + " trials";
  }

  // Settle on the recommendation; replay it unless that exact omega already ran.
  const ScoredTrial* optimized = &trials.front();
  if (!trials.front().outcome.success && !interrupted) {
    const Eigen::VectorXd best = optimizer->recommendation();
    const auto same = std::find_if(trials.begin(), trials.end(),
                                   [&](const ScoredTrial& t) { return (t.outcome.omega - best).cwiseAbs().maxCoeff() < 1e-12; });
    if (same != trials.end()) {
      optimized = &*same;
    } else {
      const int index = static_cast<int>(trials.size());
      if (std::optional<ScoredTrial> logged = trial(best, index)) {
        keep(std::move(*logged));
      } else {
        ScoredTrial replay = run_logged(runner, best, index, options.out_dir, normaliser, &options);
        replay.replay = true;
        record(std::move(replay));
      }
      optimized = &trials.back();
    }
  }

  nlohmann::json summary = base_summary(runner);
  summary["preset"] = request.kind == "bo" ? request.preset : request.kind.rfind("bo-", 0) == 0 ? request.kind.substr(3) : "";
  summary["optimizer"] = optimizer->name();
  summary["seed"] = request.seed;
  summary["goal"] = to_std(trials.front().outcome.goal);
  summary["nominal"] = outcome_json(trials.front());
  summary["optimized"] = outcome_json(*optimized);
  summary["trials"] = static_cast<int>(std::count_if(trials.begin(), trials.end(), [](const ScoredTrial& t) { return !t.replay; }));
  summary["trials_to_success"] = trials_to_success ? nlohmann::json(*trials_to_success) : nlohmann::json(nullptr);
  const std::optional<double> confidence = optimizer->confidence();
  summary["confidence"] = confidence ? nlohmann::json(*confidence) : nlohmann::json(nullptr);
  summary["converged"] = stop_reason.find("confidence") != std::string::npos || trials.front().outcome.success;
  summary["stop_reason"] = stop_reason;
  summary["interrupted"] = interrupted;
  summary["resumed_trials"] = static_cast<int>(finished.trials.size());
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

void request_stop() { stop_flag = true; }
bool stop_requested() { return stop_flag; }
void testing_clear_stop() { stop_flag = false; }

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
  summary["goal"] = to_std(t.outcome.goal);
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
