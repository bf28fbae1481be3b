#include "wbtune/optim/run_resume.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/io/file_hash.hpp"
#include "wbtune/io/yaml_map.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <string_view>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

// A file of the run to be read back must be a regular file: a named pipe would block the read.
void require_regular(const std::string& path) {
  if (const std::string what = io::not_a_regular_file(path); !what.empty())
    throw Error(path + ": " + what + ", expected a file written by wbtune; it is not opened");
}

// Reads back trials.jsonl (record::read_trial_log: a half-written last line is dropped, any
// other bad line is an Error naming it); the trials must be numbered 0, 1, 2, ... in order.
record::TrialLogFile read_finished_trials(const std::string& dir, std::ostream* progress) {
  const std::string path = (fs::path(dir) / "trials.jsonl").string();
  require_regular(path);
  record::TrialLogFile done = record::read_trial_log(path);
  for (std::size_t i = 0; i < done.records.size(); ++i)
    if (done.records[i].trial != static_cast<int>(i))
      throw Error(path + ":" + std::to_string(done.line_numbers[i]) + ": trial " + std::to_string(done.records[i].trial) +
                  " where trial " + std::to_string(i) + " was expected");
  if (done.dropped && progress) *progress << "resume: " << *done.dropped << std::endl;
  return done;
}

// What a run was started with; a resumed run must match it.
// FNV-1a (64 bits) of a file's bytes, as 16 hex digits; "unreadable" when it cannot be read.
std::string file_hash(const std::string& path) {
  const std::optional<std::uint64_t> hash = io::fnv1a_of_file(path);
  if (!hash) return "unreadable";
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(*hash));
  return text;
}


// A resumed run must have been started with the same identity (compared in run.json's own
// form, so a message shows every differing field with both values as the file does; a width
// absent there is 1); the input
// files must not have changed since (run.json of runs made before the hashes were recorded has
// none to compare).
void check_same_run(const std::string& run_file, const record::RunInfo& started, const record::RunInfo& identity) {
  nlohmann::json before = record::to_json(started), now = record::to_json(identity);
  before.erase("inputs");
  now.erase("inputs");
  nlohmann::json keys = before;
  keys.update(now);
  std::string started_with, given;  // every field that differs, e.g. both optimizer and preset
  for (const auto& [key, value] : keys.items()) {
    const nlohmann::json was = before.value(key, nlohmann::json()), is = now.value(key, nlohmann::json());
    if (was == is) continue;
    started_with += (started_with.empty() ? "" : ", ") + key + " = " + was.dump();
    given += (given.empty() ? "" : ", ") + key + " = " + is.dump();
  }
  if (!started_with.empty())
    throw Error(run_file + ": the run was started with " + started_with + "; this command gives " + given);
  // Without the hashes nothing tells an edited scenario from the one the run was made with
  // (removing the field must not switch the check off): such a run cannot be continued.
  if (!started.inputs)
    throw Error(run_file + ": no field 'inputs' (the hashes of the scenario, model and scene files the run was started "
                "with; runs from before they were recorded lack them), so resuming could mix trials of two scenarios: "
                "start a new run (or --overwrite this one)");
  for (const auto& [role, input] : identity.inputs.value()) {
    const auto it = started.inputs->find(role);
    const bool known = it != started.inputs->end();
    if (!known || it->second.hash != input.hash)
      throw Error(run_file + ": " + role + " file " + input.file + " has changed since the run started (hash " +
                  (known ? it->second.hash : "none") + ", now " + input.hash +
                  "); resuming would mix trials of two scenarios: start a new run (or --overwrite this one)");
  }
}

// A replayed record must be one this program could have written: finite, non-negative
// costs, a success consistent with the goal error, the tolerance and the failure.
void check_replayed_record(const record::TrialRecord& t, const scenario::Scenario& s, const std::string& where) {
  const auto bad = [&](const std::string& what) {
    throw Error(where + ": trial " + std::to_string(t.trial) + ": " + what +
                "; the record was edited or corrupted (start a new run, or --overwrite this one)");
  };
  const double objective = t.cost.objective;
  const double normalised = t.cost.j_T_normalised.value_or(std::numeric_limits<double>::quiet_NaN());
  const double goal_error = t.goal_error_m.value_or(std::numeric_limits<double>::quiet_NaN());
  const std::string failure = t.failure.value_or("");
  if (!std::isfinite(objective) || objective < 0.0) bad("objective " + number_text(objective) + " is not a finite number >= 0");
  const bool failed = t.failure.has_value();
  if (failed && objective < s.termination.failure_cost)
    bad("failed (" + failure + ") but its objective " + number_text(objective) + " is below the failure cost " +
        number_text(s.termination.failure_cost));
  if (!failed && !(std::abs(objective - normalised) <= 1e-9 * (1.0 + std::abs(normalised))))
    bad("objective " + number_text(objective) + " differs from its normalised cost " + number_text(normalised));
  if (t.success && (failed || t.fell || !(goal_error <= s.termination.goal_tolerance)))
    bad("says success with goal error " + number_text(goal_error) + " m (tolerance " +
        number_text(s.termination.goal_tolerance) + " m)" + (failed ? " and failure '" + failure + "'" : ""));
  if (t.fell && !failed) bad("says it fell but names no failure");
  if (!(t.sim_s >= 0.0) || t.sim_s > s.termination.time_limit + s.control_period)
    bad("simulated " + number_text(t.sim_s) + " s, outside [0, time_limit " +
        number_text(s.termination.time_limit) + " s]");
}

// The index of column `name` in a CSV header line, or nullopt.
std::optional<std::size_t> csv_column(const std::string& header, std::string_view name) {
  std::size_t index = 0;
  for (std::size_t start = 0;; ++index) {
    const std::size_t end = header.find(',', start);
    if (std::string_view(header).substr(start, end == std::string::npos ? std::string::npos : end - start) == name) return index;
    if (end == std::string::npos) return std::nullopt;
    start = end + 1;
  }
}

// The time (column trial_log::kTime, found by name in the header) of the last complete line of
// a CSV log; nullopt when the file is missing, has no time column, holds the header only or
// does not end in a newline (a trial cut short).
std::optional<double> last_logged_time(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string header;
  if (!in || !std::getline(in, header)) return std::nullopt;
  const std::optional<std::size_t> column = csv_column(header, trial_log::kTime);
  if (!column) return std::nullopt;
  in.clear();
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff start = std::max<std::streamoff>(0, size - 65536);
  in.seekg(start);
  std::string tail(static_cast<std::size_t>(size - start), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  if (tail.empty() || tail.back() != '\n') return std::nullopt;
  tail.pop_back();
  const std::size_t line_start = tail.rfind('\n') == std::string::npos ? 0 : tail.rfind('\n') + 1;
  if (start + static_cast<std::streamoff>(line_start) == 0) return std::nullopt;  // the header: no step logged
  std::string_view field = std::string_view(tail).substr(line_start);
  for (std::size_t k = 0; k < *column; ++k) {
    const std::size_t comma = field.find(',');
    if (comma == std::string_view::npos) return std::nullopt;
    field.remove_prefix(comma + 1);
  }
  const std::string text(field.substr(0, field.find(',')));
  char* end = nullptr;
  const double t = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return std::nullopt;
  return t;
}

}  // namespace

// The files a run reads, by role, with their hashes: a resumed run must read the same bytes.
std::map<std::string, record::InputFile> input_hashes(const scenario::Scenario& s) {
  std::map<std::string, record::InputFile> hashes = {{"scenario", {s.file, file_hash(s.file)}},
                                                     {"robot.model", {s.robot_model, file_hash(s.robot_model)}},
                                                     {"robot.scene", {s.scene, file_hash(s.scene)}}};
  if (!s.robot_description.empty()) hashes["robot.description"] = {s.robot_description, file_hash(s.robot_description)};
  return hashes;
}

// A replayed trial's CSV logs are whole when both end at the trial's last control step.
bool logs_complete(const std::string& stem, const record::TrialRecord& t, double control_period) {
  const std::optional<double> series = last_logged_time(stem + ".csv");
  const std::optional<double> qpos = last_logged_time(stem + "_qpos.csv");
  if (t.sim_s == 0.0) return fs::exists(stem + ".csv") && fs::exists(stem + "_qpos.csv");
  const double tol = 1e-6 + 1e-9 * t.sim_s;
  return series && qpos && std::abs(*series - t.sim_s) <= tol && *qpos >= t.sim_s - control_period - tol;
}

namespace {

// The summary of a run that finished (not interrupted, every trial it counts in the log), with
// already_finished set; nullopt when there is none. An unreadable summary is rewritten by the
// resumed run.
std::optional<record::RunSummary> finished_summary(const std::string& summary_file, std::size_t logged) {
  std::error_code ec;
  if (!fs::exists(summary_file, ec)) return std::nullopt;
  try {
    record::RunSummary done = record::read_run_summary(summary_file);
    if (!done.optimisation || done.optimisation->interrupted || done.trials < 1 || static_cast<std::size_t>(done.trials) > logged)
      return std::nullopt;
    done.already_finished = true;
    return done;
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace

// The run in the results folder, for --resume: run.json must match this command and its
// input files' hashes, every logged record must be consistent. Fills `finished`; returns the
// summary of a run that had finished (nothing to resume), else nullopt.
std::optional<record::RunSummary> read_run_to_resume(const ResumeRequest& options, const scenario::Scenario& s,
                                                     const record::RunInfo& identity, int max_trials,
                                                     record::TrialLogFile& finished) {
  const std::string run_file = (fs::path(options.out_dir) / "run.json").string();
  const std::string summary_file = (fs::path(options.out_dir) / "summary.json").string();
  require_regular(run_file);
  require_regular(summary_file);
  std::error_code ec;
  if (!fs::exists(run_file, ec)) throw Error(run_file + ": not found: " + options.out_dir + " holds no run to resume");
  check_same_run(run_file, record::read_run_info(run_file), identity);
  finished = read_finished_trials(options.out_dir, options.progress);
  if (static_cast<int>(finished.records.size()) > max_trials + 2)
    throw Error(options.out_dir + ": the log holds " + std::to_string(finished.records.size()) +
                " trials, more than --max-trials " + std::to_string(max_trials) + " allows");
  for (const record::TrialRecord& t : finished.records) check_replayed_record(t, s, (fs::path(options.out_dir) / "trials.jsonl").string());
  // A run that finished keeps its summary and its figures: there is nothing to resume.
  std::optional<record::RunSummary> done = finished_summary(summary_file, finished.records.size());
  if (done && options.progress)
    *options.progress << "resume: the run in " << options.out_dir << " finished already (" << done->optimisation->stop_reason
                      << "); its results are kept as they are" << std::endl;
  return done;
}

}  // namespace wbtune::optim
