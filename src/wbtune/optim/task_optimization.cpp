#include "wbtune/optim/task_optimization.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/optim/optimizer.hpp"
#include "wbtune/optim/results_folder.hpp"
#include "wbtune/optim/trial_score.hpp"
#include "wbtune/scenario/checked_file.hpp"
#include "wbtune/scenario/yaml_reader.hpp"

#include <unistd.h>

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


double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::vector<double> to_std(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

using scenario::CheckedFile;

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
      : out_((fs::path(dir) / "trials.jsonl").string(), CheckedFile::Mode::Truncate) {
    for (const std::string& line : kept_lines) out_.stream() << line << "\n";
    out_.flush();
  }
  // Throws Error naming the file and the system's reason when the line cannot be written.
  void append(const nlohmann::json& line) {
    out_.stream() << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    out_.flush();
  }
  void close() { out_.close(); }

 private:
  CheckedFile out_;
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
  // A number out of int's range would be undefined behaviour to convert: check it first.
  const nlohmann::json& index = j.at("trial");
  if (!index.is_number_integer() || index.get<long long>() < 0 || index.get<long long>() > 1000000)
    throw Error("\"trial\" is " + index.dump() + ", expected a whole number in [0, 1000000]");
  t.index = index.get<int>();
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
// A file of the run to be read back must be a regular file: a named pipe would block the read.
void require_regular(const std::string& path) {
  if (const std::string what = scenario::not_a_regular_file(path); !what.empty())
    throw Error(path + ": " + what + ", expected a file written by wbtune; it is not opened");
}

FinishedTrials read_finished_trials(const std::string& dir, std::ostream* progress) {
  const std::string path = (fs::path(dir) / "trials.jsonl").string();
  require_regular(path);
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the log of the run to resume");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  FinishedTrials done;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      ScoredTrial t;
      try {
        t = trial_from_json(nlohmann::json::parse(lines[i]));
      } catch (const Error& e) {
        throw Error(path + ":" + std::to_string(i + 1) + ": " + e.what());
      }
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

// Written to PATH.tmp (a new file: a link or anything else in its place is removed, never
// followed), checked, then renamed over PATH, so a reader never sees a half-written file.
void write_json(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(path, ec)))
    throw Error(path + ": cannot write the file (a directory is in its place)");
  if (fs::symlink_status(tmp, ec).type() != fs::file_type::not_found && !fs::is_directory(fs::symlink_status(tmp, ec)))
    fs::remove(tmp, ec);
  CheckedFile out(tmp, CheckedFile::Mode::Exclusive);
  // Non-UTF-8 text (a scenario name) is written with replacement characters, not an exception.
  out.stream() << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  out.close();
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp);
    throw Error(path + ": cannot write the file (" + ec.message() + ")");
  }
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

// FNV-1a (64 bits) of a file's bytes, as 16 hex digits; "unreadable" when it cannot be read.
std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "unreadable";
  std::uint64_t h = 1469598103934665603ull;
  char buffer[1 << 14];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ull;
    }
    if (!in) break;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// The files a run reads, by role, with their hashes: a resumed run must read the same bytes.
nlohmann::json input_hashes(const scenario::Scenario& s) {
  return {{"scenario", {{"file", s.file}, {"hash", file_hash(s.file)}}},
          {"robot.model", {{"file", s.robot_model}, {"hash", file_hash(s.robot_model)}}},
          {"robot.scene", {{"file", s.scene}, {"hash", file_hash(s.scene)}}}};
}

// A resumed run must have been started with the same identity; the input files must not have
// changed since (run.json of runs made before the hashes were recorded has none to compare).
void check_same_run(const std::string& run_file, const nlohmann::json& started, const nlohmann::json& identity) {
  for (const auto& [key, value] : identity.items()) {
    if (key == "inputs") continue;
    if (started.value(key, nlohmann::json()) != value)
      throw Error(run_file + ": the run was started with " + key + " = " + started.value(key, nlohmann::json()).dump() +
                  ", this command gives " + value.dump());
  }
  // Without the hashes nothing tells an edited scenario from the one the run was made with
  // (removing the field must not switch the check off): such a run cannot be continued.
  if (!started.contains("inputs"))
    throw Error(run_file + ": no field 'inputs' (the hashes of the scenario, model and scene files the run was started "
                "with; runs from before they were recorded lack them), so resuming could mix trials of two scenarios: "
                "start a new run (or --overwrite this one)");
  if (!started.at("inputs").is_object())
    throw Error(run_file + ": field 'inputs' is " + started.at("inputs").dump() + ", expected an object of file hashes");
  for (const auto& [role, now] : identity.at("inputs").items()) {
    const nlohmann::json before = started.at("inputs").value(role, nlohmann::json());
    const bool known = before.is_object() && before.contains("hash") && before.at("hash").is_string();
    if (!known || before.at("hash") != now.at("hash"))
      throw Error(run_file + ": " + role + " file " + now.at("file").get<std::string>() +
                  " has changed since the run started (hash " + (known ? before.at("hash").get<std::string>() : "none") +
                  ", now " + now.at("hash").get<std::string>() +
                  "); resuming would mix trials of two scenarios: start a new run (or --overwrite this one)");
  }
}

// A replayed record must be one this program could have written: finite, non-negative
// costs, a success consistent with the goal error, the tolerance and the failure.
void check_replayed_record(const ScoredTrial& t, const scenario::Scenario& s, const std::string& where) {
  const auto bad = [&](const std::string& what) {
    throw Error(where + ": trial " + std::to_string(t.index) + ": " + what +
                "; the record was edited or corrupted (start a new run, or --overwrite this one)");
  };
  if (!std::isfinite(t.objective) || t.objective < 0.0) bad("objective " + std::to_string(t.objective) + " is not a finite number >= 0");
  const bool failed = !t.outcome.failure.empty();
  if (failed && t.objective < s.termination.failure_cost)
    bad("failed (" + t.outcome.failure + ") but its objective " + std::to_string(t.objective) + " is below the failure cost " +
        std::to_string(s.termination.failure_cost));
  if (!failed && !(std::abs(t.objective - t.cost.normalised) <= 1e-9 * (1.0 + std::abs(t.cost.normalised))))
    bad("objective " + std::to_string(t.objective) + " differs from its normalised cost " + std::to_string(t.cost.normalised));
  if (t.outcome.success && (failed || t.outcome.fell || !(t.outcome.goal_error <= s.termination.goal_tolerance)))
    bad("says success with goal error " + std::to_string(t.outcome.goal_error) + " m (tolerance " +
        std::to_string(s.termination.goal_tolerance) + " m)" + (failed ? " and failure '" + t.outcome.failure + "'" : ""));
  if (t.outcome.fell && !failed) bad("says it fell but names no failure");
  if (!(t.outcome.sim_time >= 0.0) || t.outcome.sim_time > s.termination.time_limit + s.control_period)
    bad("simulated " + std::to_string(t.outcome.sim_time) + " s, outside [0, time_limit " +
        std::to_string(s.termination.time_limit) + " s]");
}

// The first field of the last complete line of a CSV log; nullopt when the file is missing,
// empty, a header only or does not end in a newline (a trial cut short).
std::optional<double> last_logged_time(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size <= 0) return std::nullopt;
  const std::streamoff start = std::max<std::streamoff>(0, size - 65536);
  in.seekg(start);
  std::string tail(static_cast<std::size_t>(size - start), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  if (tail.empty() || tail.back() != '\n') return std::nullopt;
  tail.pop_back();
  const std::string line = tail.substr(tail.rfind('\n') == std::string::npos ? 0 : tail.rfind('\n') + 1);
  char* end = nullptr;
  const double t = std::strtod(line.c_str(), &end);
  if (end == line.c_str()) return std::nullopt;  // the header: no step logged
  return t;
}

// A replayed trial's CSV logs are whole when both end at the trial's last control step.
bool logs_complete(const std::string& stem, const ScoredTrial& t, double control_period) {
  const std::optional<double> series = last_logged_time(stem + ".csv");
  const std::optional<double> qpos = last_logged_time(stem + "_qpos.csv");
  if (t.outcome.sim_time == 0.0) return fs::exists(stem + ".csv") && fs::exists(stem + "_qpos.csv");
  const double tol = 1e-6 + 1e-9 * t.outcome.sim_time;
  return series && qpos && std::abs(*series - t.outcome.sim_time) <= tol && *qpos >= t.outcome.sim_time - control_period - tol;
}

// The best trial observed: a success before a failure, then the lower objective, then the earlier.
const ScoredTrial& best_observed(const std::vector<ScoredTrial>& trials) {
  const ScoredTrial* best = &trials.front();
  for (const ScoredTrial& t : trials)
    if ((t.outcome.success && !best->outcome.success) ||
        (t.outcome.success == best->outcome.success && t.objective < best->objective))
      best = &t;
  return *best;
}

ScoredTrial run_logged(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index, const std::string& dir,
                       cost::CostNormaliser& normaliser, const TaskOptimizationOptions* options = nullptr) {
  const std::string stem = trial_stem(dir, index);
  const scenario::FaultInjection fault =
      options && options->inject_fault ? options->inject_fault(index) : scenario::FaultInjection{};
  scenario::TrialOutcome outcome = runner.run(omega, {stem + ".csv", stem + "_qpos.csv"}, fault);
  if (outcome.interrupted) {  // no result: nothing of it stays in the folder, --resume runs it again
    std::error_code ignored;
    fs::remove(stem + ".csv", ignored);
    fs::remove(stem + "_qpos.csv", ignored);
    throw Interrupted("interrupted during trial " + std::to_string(index) + " at t = " + std::to_string(outcome.sim_time) +
                      " s (continue with --resume)");
  }
  return score(index, std::move(outcome), normaliser, runner.scenario().termination.failure_cost);
}

// The run in the results folder, for --resume: run.json must match this command and its
// input files' hashes, every logged record must be consistent. Fills `finished`; returns the
// summary of a run that had finished (nothing to resume), else nullopt.
std::optional<nlohmann::json> read_run_to_resume(const TaskOptimizationOptions& options, const scenario::Scenario& s,
                                                 const nlohmann::json& identity, int max_trials, FinishedTrials& finished) {
  const std::string run_file = (fs::path(options.out_dir) / "run.json").string();
  const std::string summary_file = (fs::path(options.out_dir) / "summary.json").string();
  require_regular(run_file);
  require_regular(summary_file);
  std::ifstream in(run_file);
  if (!in) throw Error(run_file + ": not found: " + options.out_dir + " holds no run to resume");
  nlohmann::json started;
  try {
    started = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(run_file + ": unreadable (" + e.what() + ")");
  }
  if (!started.is_object()) throw Error(run_file + ": unreadable (expected a JSON object)");
  check_same_run(run_file, started, identity);
  finished = read_finished_trials(options.out_dir, options.progress);
  if (static_cast<int>(finished.trials.size()) > max_trials + 2)
    throw Error(options.out_dir + ": the log holds " + std::to_string(finished.trials.size()) +
                " trials, more than --max-trials " + std::to_string(max_trials) + " allows");
  for (const ScoredTrial& t : finished.trials) check_replayed_record(t, s, (fs::path(options.out_dir) / "trials.jsonl").string());
  // A run that finished keeps its summary and its figures: there is nothing to resume.
  if (std::ifstream previous{summary_file}) {
    try {
      nlohmann::json done = nlohmann::json::parse(previous);
      if (done.is_object() && done.value("interrupted", true) == false && done.value("trials", -1) >= 1 &&
          static_cast<std::size_t>(done.value("trials", 0)) <= finished.trials.size()) {
        if (options.progress)
          *options.progress << "resume: the run in " << options.out_dir << " finished already ("
                            << done.value("stop_reason", std::string("?")) << "); its results are kept as they are"
                            << std::endl;
        done["already_finished"] = true;
        return done;
      }
    } catch (const nlohmann::json::exception&) {
      // An unreadable summary is rewritten by the resumed run.
    }
  }
  return std::nullopt;
}

}  // namespace

nlohmann::json optimize_task(const scenario::TrialRunner& runner, const TaskOptimizationOptions& options) {
  const auto wall_start = Clock::now();
  const scenario::Scenario& s = runner.scenario();
  const ResultsFolder folder({options.out_dir, "--out", options.resume, options.overwrite, {s.file, s.robot_model, s.scene}});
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
  const std::string summary_file = (fs::path(options.out_dir) / "summary.json").string();
  nlohmann::json identity = run_identity(runner, request);
  identity["inputs"] = input_hashes(s);
  FinishedTrials finished;
  if (options.resume) {
    if (std::optional<nlohmann::json> done = read_run_to_resume(options, s, identity, max_trials, finished)) return *done;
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
  // Trial i from the log when it is there, else run (and log) it. A logged trial whose CSV logs
  // are missing or cut short (a full disk, a kill) is run again to rewrite them; the same
  // omega gives the same trial, which is checked.
  const auto trial = [&](const Eigen::VectorXd& omega, int i) -> std::optional<ScoredTrial> {
    if (i >= static_cast<int>(finished.trials.size())) return std::nullopt;
    ScoredTrial t = finished.trials[static_cast<std::size_t>(i)];
    if ((t.outcome.omega - omega).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + omega.cwiseAbs().maxCoeff()))
      throw Error(options.out_dir + "/trials.jsonl: trial " + std::to_string(i) +
                  " does not match what the optimiser proposes now; was the run made with another build or scenario?");
    if (!logs_complete(trial_stem(options.out_dir, i), t, s.control_period)) {
      const ScoredTrial again = run_logged(runner, omega, i, options.out_dir, normaliser, &options);
      if (std::abs(again.objective - t.objective) > 1e-9 * (1.0 + std::abs(t.objective)))
        throw Error(options.out_dir + "/trials.jsonl: trial " + std::to_string(i) + " run again to rewrite its CSV logs cost " +
                    std::to_string(again.objective) + ", the log says " + std::to_string(t.objective));
      if (options.progress)
        *options.progress << "resume: the CSV logs of trial " << i << " were missing or short; rewritten" << std::endl;
    }
    return t;
  };
  // The first replayed trial that has first-trial scalings gives them back to the normaliser.
  const auto restore_scalings = [&](const ScoredTrial& t) {
    if (!normaliser.has_scalings() && std::isfinite(t.cost.scalings.first_trial_max_energy) &&
        std::isfinite(t.cost.scalings.first_trial_total))
      normaliser.restore(t.cost.scalings);
  };

  // Algorithm 1, lines 1-3: the nominal trial.
  if (std::optional<ScoredTrial> nominal = trial(runner.default_omega(), 0)) {
    restore_scalings(*nominal);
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
    optimizer->observe_trial(trials.front().outcome.omega, trials.front().objective, !trials.front().outcome.failure.empty());
    for (int i = 1; i <= max_trials; ++i) try {
      if (stop_requested()) throw Interrupted("interrupted after trial " + std::to_string(i - 1) + " (continue with --resume)");
      const auto update_start = Clock::now();
      const Eigen::VectorXd omega = optimizer->suggest();
      const double update_s = seconds_since(update_start);
      const std::optional<double> confidence = optimizer->confidence();
      if (std::optional<ScoredTrial> logged = trial(omega, i)) {
        restore_scalings(*logged);
        optimizer->observe_trial(logged->outcome.omega, logged->objective, !logged->outcome.failure.empty());
        if (logged->outcome.success && !trials_to_success) trials_to_success = i;
        keep(std::move(*logged));
      } else {
        ScoredTrial t = run_logged(runner, omega, i, options.out_dir, normaliser, &options);
        t.bo_update_s = update_s;
        t.confidence = confidence;
        optimizer->observe_trial(omega, t.objective, !t.outcome.failure.empty());
        if (t.outcome.success && !trials_to_success) trials_to_success = i;
        record(std::move(t));
      }
      stop_reason = optimizer->stop_reason();
      if (!stop_reason.empty()) break;
    } catch (const Interrupted& e) {  // in the trial under way or in the optimiser's step
      interrupted = true;
      stop_reason = e.what();
      break;
    }
    if (stop_reason.empty()) stop_reason = "reached the maximum of " + std::to_string(max_trials) + " trials";
  }

  // The optimiser's recommendation (Algorithm 1, line 13); replay it unless that exact omega already ran.
  std::optional<std::size_t> recommended;
  if (!trials.front().outcome.success && !interrupted) try {
    const Eigen::VectorXd best = optimizer->recommendation();
    const auto same = std::find_if(trials.begin(), trials.end(),
                                   [&](const ScoredTrial& t) { return (t.outcome.omega - best).cwiseAbs().maxCoeff() < 1e-12; });
    if (same != trials.end()) {
      recommended = static_cast<std::size_t>(same - trials.begin());
    } else {
      const int index = static_cast<int>(trials.size());
      if (std::optional<ScoredTrial> logged = trial(best, index)) {
        keep(std::move(*logged));
      } else {
        ScoredTrial replay = run_logged(runner, best, index, options.out_dir, normaliser, &options);
        replay.replay = true;
        record(std::move(replay));
      }
      recommended = trials.size() - 1;
    }
  } catch (const Interrupted& e) {
    interrupted = true;
    stop_reason = std::string(e.what()) + ", while the optimiser's recommendation was being found or replayed";
  }
  log.close();
  // The result is the best trial observed (a success first, then the lowest cost), whatever
  // stopped the run; the optimiser's own recommendation is kept beside it.
  const ScoredTrial& optimized = best_observed(trials);

  nlohmann::json summary = base_summary(runner);
  summary["preset"] = request.kind == "bo" ? request.preset : request.kind.rfind("bo-", 0) == 0 ? request.kind.substr(3) : "";
  summary["optimizer"] = optimizer->name();
  summary["seed"] = request.seed;
  summary["goal"] = to_std(trials.front().outcome.goal);
  summary["nominal"] = outcome_json(trials.front());
  summary["optimized"] = outcome_json(optimized);
  summary["recommended"] = recommended ? outcome_json(trials[*recommended]) : nlohmann::json(nullptr);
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
  const cost::CostScalings scalings = normaliser.has_scalings()
                                          ? normaliser.scalings()
                                          : cost::CostScalings{std::numeric_limits<double>::quiet_NaN(),
                                                               std::numeric_limits<double>::quiet_NaN()};
  summary["cost_scalings"] = {{"first_trial_max_energy", scalings.first_trial_max_energy},
                              {"first_trial_total", scalings.first_trial_total}};
  if (!trials.front().outcome.success) {
    const nlohmann::json surrogate = surrogate_json(*optimizer, runner, trials, optimized.outcome.omega);
    if (!surrogate.is_null()) write_json((fs::path(options.out_dir) / "surrogate.json").string(), surrogate);
  }
  summary["wall_s"] = seconds_since(wall_start);
  write_json(summary_file, summary);
  return summary;
}

void request_stop() { wbtune::request_stop(); }
bool stop_requested() { return wbtune::stop_requested(); }
void testing_clear_stop() { wbtune::clear_stop_request(); }

nlohmann::json rollout_task(const scenario::TrialRunner& runner, const std::optional<Eigen::VectorXd>& omega,
                            const std::string& out_dir, std::ostream* progress, bool overwrite) {
  const auto wall_start = Clock::now();
  const scenario::Scenario& s = runner.scenario();
  const ResultsFolder folder({out_dir, "--out", false, overwrite, {s.file, s.robot_model, s.scene}});
  TrialLog log(out_dir);
  const std::vector<std::string> names = runner.variable_names();
  cost::CostNormaliser normaliser(runner.scenario().cost);
  const ScoredTrial t = run_logged(runner, omega.value_or(runner.default_omega()), 0, out_dir, normaliser);
  log.append(trial_json(t, names));
  log.close();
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
