#include "wbtune/optim/trial_batch.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/io/checked_file.hpp"
#include "wbtune/optim/trial_score.hpp"
#include "wbtune/parallel/mpi_pool.hpp"
#include "wbtune/parallel/process_pool.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <ctime>
#include <limits>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) { return std::chrono::duration<double>(to - from).count(); }

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the trial's CSV log back");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void remove_logs(const std::string& dir, int index) {
  std::error_code ignored;
  fs::remove(trial_stem(dir, index) + ".csv", ignored);
  fs::remove(trial_stem(dir, index) + "_qpos.csv", ignored);
}

// The CSV logs a rank sent back, written into the results folder (rank 0 writes every file).
void write_inline_logs(const std::string& dir, int index, const nlohmann::json& result) {
  for (const auto& [key, suffix] : {std::pair<const char*, const char*>{"csv", ".csv"}, {"qpos_csv", "_qpos.csv"}}) {
    io::CheckedFile out(trial_stem(dir, index) + suffix, io::CheckedFile::Mode::Truncate);
    out.stream() << result.at(key).get<std::string>();
    out.close();
  }
}

nlohmann::json trial_item(const BatchSetup& setup, int index, const Eigen::VectorXd& omega, bool inline_logs) {
  return {{"trial", index},
          {"omega", std::vector<double>(omega.data(), omega.data() + omega.size())},
          {"dir", setup.out_dir},
          {"inline_logs", inline_logs}};
}

// A trial's outcome crosses from worker to caller as JSON. nlohmann writes doubles so that they
// read back bit for bit; JSON has no NaN or infinity, so those travel as text.
nlohmann::json number_json(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
}

double number_from(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string text = j.get<std::string>();
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  throw Error("a trial outcome from a worker holds the number '" + text + "'");
}

nlohmann::json outcome_json(const scenario::TrialOutcome& o) {
  const cost::CostSums& c = o.sums;
  nlohmann::json omega = nlohmann::json::array(), goal = nlohmann::json::array();
  for (Eigen::Index i = 0; i < o.omega.size(); ++i) omega.push_back(number_json(o.omega(i)));
  for (int i = 0; i < 3; ++i) goal.push_back(number_json(o.goal(i)));
  return {{"omega", omega},
          {"sums", {c.steps, number_json(c.duration), number_json(c.tracking), number_json(c.goal), number_json(c.energy),
                    number_json(c.tracking_dt), number_json(c.goal_dt), number_json(c.energy_dt), number_json(c.max_energy),
                    number_json(c.min_goal_error_sq)}},
          {"success", o.success},
          {"goal_error", number_json(o.goal_error)},
          {"goal", goal},
          {"fell", o.fell},
          {"failure", o.failure},
          {"sim_time", number_json(o.sim_time)},
          {"wall_time", number_json(o.wall_time)},
          {"degraded_steps", o.degraded_steps}};
}

scenario::TrialOutcome outcome_from(const nlohmann::json& j) {
  scenario::TrialOutcome o;
  const nlohmann::json& omega = j.at("omega");
  o.omega.resize(static_cast<Eigen::Index>(omega.size()));
  for (std::size_t i = 0; i < omega.size(); ++i) o.omega(static_cast<Eigen::Index>(i)) = number_from(omega[i]);
  const nlohmann::json& c = j.at("sums");
  o.sums = {c.at(0).get<int>(),      number_from(c.at(1)), number_from(c.at(2)), number_from(c.at(3)),
            number_from(c.at(4)),    number_from(c.at(5)), number_from(c.at(6)), number_from(c.at(7)),
            number_from(c.at(8)),    number_from(c.at(9))};
  o.success = j.at("success").get<bool>();
  o.goal_error = number_from(j.at("goal_error"));
  for (int i = 0; i < 3; ++i) o.goal(i) = number_from(j.at("goal").at(static_cast<std::size_t>(i)));
  o.fell = j.at("fell").get<bool>();
  o.failure = j.at("failure").get<std::string>();
  o.sim_time = number_from(j.at("sim_time"));
  o.wall_time = number_from(j.at("wall_time"));
  o.degraded_steps = j.at("degraded_steps").get<int>();
  return o;
}

// The outcome in a worker's result; an Error naming the trial when it is unreadable.
scenario::TrialOutcome outcome_in(const nlohmann::json& result, int index) {
  try {
    return outcome_from(result.at("outcome"));
  } catch (const nlohmann::json::exception& e) {
    throw Error("the worker of trial " + std::to_string(index) + " sent an unreadable outcome (" + e.what() + ")");
  }
}

std::string worker_error(const nlohmann::json& result) {
  if (result.is_object() && result.contains("error") && result["error"].is_string()) return result["error"].get<std::string>();
  return "";
}

// One batch over local worker processes: each trial in a child of its own, results handed on
// in order, a dead worker's trial started once more.
class LocalBatch {
 public:
  LocalBatch(const BatchSetup& setup, int first_index, const std::vector<Eigen::VectorXd>& omegas,
             const std::function<void(int, scenario::TrialOutcome&)>& on_finished)
      : setup_(setup), first_(first_index), omegas_(omegas), on_finished_(on_finished),
        scratch_(fs::temp_directory_path() / ("wbtune-workers-" + std::to_string(getpid()))) {
    fs::create_directories(scratch_);
  }
  ~LocalBatch() {
    stop_workers();
    std::error_code ignored;
    fs::remove_all(scratch_, ignored);
  }

  BatchOutcome run() {
    for (int k = 0; k < static_cast<int>(omegas_.size()); ++k) start(k);
    while (!running_.empty() && !outcome_.interrupted) {
      if (stop_requested()) {
        stop("interrupted during trial " + std::to_string(first_ + outcome_.finished) + " (continue with --resume)", true);
        break;
      }
      if (!poll_all()) pause();
    }
    stop_workers();
    for (int k = outcome_.finished; k < static_cast<int>(omegas_.size()); ++k) remove_logs(setup_.out_dir, first_ + k);
    return outcome_;
  }

 private:
  struct Worker {
    parallel::ChildJob child;
    Clock::time_point started;
    int attempt = 1;
  };

  void start(int k, int attempt = 1) {
    const nlohmann::json item = trial_item(setup_, first_ + k, omegas_[static_cast<std::size_t>(k)], false);
    const scenario::TrialRunner& runner = *setup_.runner;
    const auto& fault = setup_.inject_fault;
    const parallel::Job job = [&runner, &fault, item](int) { return run_trial_item(runner, item, fault); };
    running_[k] = {parallel::start_child(job, first_ + k, scratch_, "trial"), Clock::now(), attempt};
  }

  // Takes in every worker that ended; false when none did.
  bool poll_all() {
    bool any = false;
    for (auto it = running_.begin(); it != running_.end() && !outcome_.interrupted;) {
      std::optional<nlohmann::json> result = parallel::poll_child(it->second.child);
      if (!result) {
        ++it;
        continue;
      }
      any = true;
      const int k = it->first;
      const Worker worker = it->second;
      it = running_.erase(it);
      take(k, worker, *result);
    }
    return any;
  }

  void take(int k, const Worker& worker, const nlohmann::json& result) {
    const int index = first_ + k;
    if (const std::string error = worker_error(result); !error.empty()) {
      if (worker.attempt == 1) {
        std::fprintf(stderr, "optimize: trial %d: %s; starting it again in a new worker\n", index, error.c_str());
        start(k, 2);
        return;
      }
      // The trials before it may still finish and be logged; those after it are given up.
      stop("trial " + std::to_string(index) + " could not be run: " + error +
               ", in a second worker too; the trials before it are kept (continue with --resume)",
           false);
      for (auto it = running_.upper_bound(k); it != running_.end(); it = running_.erase(it)) parallel::stop_child(it->second.child);
      for (auto it = held_.upper_bound(k); it != held_.end();) it = held_.erase(it);
      return;
    }
    if (result.value("interrupted", false)) {
      stop("interrupted during trial " + std::to_string(index) + " (continue with --resume)", true);
      return;
    }
    held_[k] = {outcome_in(result, index), seconds_between(worker.started, Clock::now())};
    hand_on();
  }

  // Every held outcome whose predecessors are all handed on, until a stop is requested (then
  // the rest are dropped, as the trials still running are).
  void hand_on() {
    for (auto it = held_.find(outcome_.finished); it != held_.end() && !stop_requested(); it = held_.find(outcome_.finished)) {
      auto [trial, worker_s] = std::move(it->second);
      held_.erase(it);
      outcome_.overhead_s += std::max(0.0, worker_s - trial.wall_time);
      on_finished_(outcome_.finished, trial);
      ++outcome_.finished;
    }
  }

  // The first reason the batch stopped is the one reported.
  void stop(const std::string& why, bool interrupted) {
    if (outcome_.stopped.empty()) outcome_.stopped = why;
    outcome_.interrupted = outcome_.interrupted || interrupted;
  }

  void stop_workers() {
    for (auto& [k, worker] : running_) parallel::stop_child(worker.child);
    running_.clear();
  }

  static void pause() {
    const timespec delay{0, 1'000'000};  // 1 ms: a trial takes about a second
    nanosleep(&delay, nullptr);
  }

  const BatchSetup& setup_;
  const int first_;
  const std::vector<Eigen::VectorXd>& omegas_;
  const std::function<void(int, scenario::TrialOutcome&)>& on_finished_;
  const fs::path scratch_;
  std::map<int, Worker> running_;
  std::map<int, std::pair<scenario::TrialOutcome, double>> held_;  // finished, waiting for an earlier trial
  BatchOutcome outcome_;
};

// One batch over the ranks of an MPI job: every item to a free rank, results in item order,
// logs sent back inline. The batch is finished before a stop request is honoured.
BatchOutcome run_on_ranks(const BatchSetup& setup, int first_index, const std::vector<Eigen::VectorXd>& omegas,
                          const std::function<void(int, scenario::TrialOutcome&)>& on_finished) {
  std::vector<nlohmann::json> items;
  for (std::size_t k = 0; k < omegas.size(); ++k) items.push_back(trial_item(setup, first_index + static_cast<int>(k), omegas[k], true));
  BatchOutcome outcome;
  const scenario::TrialRunner& runner = *setup.runner;
  const auto started = Clock::now();
  double longest_rollout = 0.0;
  setup.mpi->run_items("trial", items, [&runner](const nlohmann::json& item) { return run_trial_item(runner, item); },
                       [&](int k, const nlohmann::json& result) {
                         if (!outcome.stopped.empty()) return;
                         const int index = first_index + k;
                         if (const std::string error = worker_error(result); !error.empty()) {
                           outcome.stopped = "trial " + std::to_string(index) + " could not be run: " + error +
                                             "; the trials before it are kept (continue with --resume)";
                           return;
                         }
                         if (result.value("interrupted", false)) {
                           outcome.stopped = "interrupted during trial " + std::to_string(index) + " (continue with --resume)";
                           outcome.interrupted = true;
                           return;
                         }
                         scenario::TrialOutcome trial = outcome_in(result, index);
                         write_inline_logs(setup.out_dir, index, result);
                         longest_rollout = std::max(longest_rollout, trial.wall_time);
                         on_finished(k, trial);
                         ++outcome.finished;
                       });
  // The items ran side by side: the batch's wall time beyond its longest rollout, for each.
  outcome.overhead_s = outcome.finished * std::max(0.0, seconds_between(started, Clock::now()) - longest_rollout);
  return outcome;
}

}  // namespace

std::string trial_stem(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "trial_%04d", index);
  return (fs::path(dir) / name).string();
}

scenario::TrialOutcome run_trial_logs(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                                      const std::string& dir, const scenario::FaultInjection& fault) {
  const std::string stem = trial_stem(dir, index);
  scenario::TrialOutcome outcome = scenario::run_with_fault(runner, omega, {stem + ".csv", stem + "_qpos.csv"}, fault);
  if (outcome.interrupted) {  // no result: nothing of it stays in the folder, --resume runs it again
    remove_logs(dir, index);
    throw Interrupted("interrupted during trial " + std::to_string(index) + " at t = " + number_text(outcome.sim_time) +
                      " s (continue with --resume)");
  }
  return outcome;
}

record::TrialRecord score_into_record(const scenario::TrialRunner& runner, int index, scenario::TrialOutcome& outcome,
                                      cost::CostNormaliser& normaliser) {
  const TrialScore score = score_trial(outcome, normaliser, runner.scenario().termination.failure_cost);
  return make_trial_record(index, outcome, score, runner.variable_names());
}

record::TrialRecord run_trial(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                              const std::string& dir, cost::CostNormaliser& normaliser, const scenario::FaultInjection& fault) {
  scenario::TrialOutcome outcome = run_trial_logs(runner, omega, index, dir, fault);
  return score_into_record(runner, index, outcome, normaliser);
}

nlohmann::json run_trial_item(const scenario::TrialRunner& runner, const nlohmann::json& item,
                              const std::function<scenario::FaultInjection(int trial)>& inject_fault) {
  const int index = item.at("trial").get<int>();
  const std::vector<double> values = item.at("omega").get<std::vector<double>>();
  const Eigen::VectorXd omega = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  const bool inline_logs = item.at("inline_logs").get<bool>();
  // A rank writes its logs in a folder of its own and sends them back.
  const std::string dir = inline_logs ? (fs::temp_directory_path() / ("wbtune-rank-trial-" + std::to_string(getpid()))).string()
                                      : item.at("dir").get<std::string>();
  if (inline_logs) fs::create_directories(dir);
  const scenario::FaultInjection fault = inject_fault ? inject_fault(index) : scenario::FaultInjection{};
  nlohmann::json result;
  try {
    result["outcome"] = outcome_json(run_trial_logs(runner, omega, index, dir, fault));
  } catch (const Interrupted&) {
    result = {{"interrupted", true}};
  }
  if (inline_logs) {
    if (result.contains("outcome")) {
      result["csv"] = read_whole(trial_stem(dir, index) + ".csv");
      result["qpos_csv"] = read_whole(trial_stem(dir, index) + "_qpos.csv");
    }
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  return result;
}

BatchOutcome run_batch(const BatchSetup& setup, int first_index, const std::vector<Eigen::VectorXd>& omegas,
                       const std::function<void(int k, scenario::TrialOutcome& outcome)>& on_finished) {
  if (!setup.runner) throw Error("run_batch: no trial runner");
  if (omegas.empty()) return {};
  if (setup.mpi) return run_on_ranks(setup, first_index, omegas, on_finished);
  LocalBatch batch(setup, first_index, omegas, on_finished);
  return batch.run();
}

}  // namespace wbtune::optim
