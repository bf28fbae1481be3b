#include "wbtune/scenario/executed_trial.hpp"

#include "wbtune/common/text.hpp"
#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/scenario/trial_scoring.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace wbtune::scenario {

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The lines of the log with their 1-based numbers, blank lines dropped.
struct Line {
  int number;
  std::string_view text;
};
std::vector<Line> lines_of(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    ++number;
    if (!trimmed(line).empty()) lines.push_back({number, trimmed(line)});
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return lines;
}

// Where the named columns are in the header; what the reference requires and what is optional.
class LogColumns {
 public:
  LogColumns(const std::vector<std::string_view>& header, const TrialReference& reference, const std::string& where, int line)
      : where_(where), line_(line) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      const std::string name(trimmed(header[i]));
      if (name.empty()) refuse("column " + std::to_string(i + 1) + " has no name");
      if (!index_.emplace(name, static_cast<int>(i)).second) refuse("column '" + name + "' appears twice");
      if (name.starts_with(trial_log::kTaskErrorPrefix)) task_errors.push_back({name, static_cast<int>(i)});
    }
    t = required(trial_log::kTime);
    for (int a = 0; a < 3; ++a) actual[a] = required(trial_log::kActual[a]);
    const bool goal_is_scored = reference.goal_task().name == reference.scored().name;
    for (int a = 0; a < 3; ++a)
      goal_actual[a] = goal_is_scored ? optional(trial_log::kGoalActual[a]).value_or(actual[a]) : required(trial_log::kGoalActual[a]);
    for (const std::string& joint : reference.torque_joints) tau.push_back(required(trial_log::torque_column(joint)));
    fell = optional(trial_log::kFell);
    stopped = optional(trial_log::kStopped);
    degraded = optional(trial_log::kDegraded);
  }

  int t;
  int actual[3], goal_actual[3];
  std::vector<int> tau;
  std::optional<int> fell, stopped, degraded;
  struct Named {
    std::string name;
    int index;
  };
  std::vector<Named> task_errors;

 private:
  int required(std::string_view name) {
    const auto it = index_.find(std::string(name));
    if (it == index_.end()) refuse("no column '" + std::string(name) + "'" + listed_hint());
    return it->second;
  }
  std::optional<int> optional(std::string_view name) const {
    const auto it = index_.find(std::string(name));
    return it == index_.end() ? std::nullopt : std::optional<int>(it->second);
  }
  std::string listed_hint() const {
    return " (a trial log needs t, act_x, act_y, act_z, a tau_<joint> column for every actuated joint, and goal_act_x..z when "
           "the goal task is not the scored one: docs/external-trials.md)";
  }
  [[noreturn]] void refuse(const std::string& why) const { throw LogRefused(where_ + ": line " + std::to_string(line_) + ": " + why); }

  std::map<std::string, int> index_;
  const std::string& where_;
  int line_;
};

// 'text' in quotes (built step by step: GCC 12 warns falsely on "'" + std::string(...)).
std::string quoted(std::string_view text) {
  std::string q(1, '\'');
  q.append(text);
  q.push_back('\'');
  return q;
}

class RowReader {
 public:
  RowReader(const std::vector<std::string_view>& fields, const std::vector<std::string_view>& header, const std::string& where,
            int line)
      : fields_(fields), header_(header), where_(where), line_(line) {}

  double number(int column) const {
    const std::string_view text = trimmed(fields_[static_cast<std::size_t>(column)]);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
      refuse(column, quoted(text) + " is not a number");
    if (!std::isfinite(value)) refuse(column, quoted(text) + " is not finite");
    return value;
  }
  bool flag(const std::optional<int>& column) const {
    if (!column) return false;
    const double v = number(*column);
    if (v != 0.0 && v != 1.0) refuse(*column, number_text(v) + " is not a flag (0 or 1)");
    return v == 1.0;
  }
  [[noreturn]] void refuse(int column, const std::string& why) const {
    throw LogRefused(where_ + ": line " + std::to_string(line_) + ", column '" + std::string(trimmed(header_[static_cast<std::size_t>(column)])) +
                     "': " + why);
  }

 private:
  const std::vector<std::string_view>& fields_;
  const std::vector<std::string_view>& header_;
  const std::string& where_;
  int line_;
};

// The comment lines before the header: one must name the trial.
std::string read_trial_id(const std::vector<Line>& lines, std::size_t& first, const std::string& where) {
  std::optional<std::string> id;
  for (; first < lines.size() && lines[first].text.starts_with('#'); ++first)
    if (lines[first].text.starts_with(trimmed(trial_log::kTrialIdComment)))
      id = std::string(trimmed(lines[first].text.substr(trimmed(trial_log::kTrialIdComment).size())));
  if (!id)
    throw LogRefused(where + ": no '" + std::string(trial_log::kTrialIdComment) +
                     "ID' line before the header (the ID is the trial_id of the trial's reference)");
  return *id;
}

void check_time(double t, double previous, std::size_t row, const TrialReference& reference, const RowReader& reader, int column) {
  const double tolerance = 1e-9 * (1.0 + reference.time_limit);
  if (row == 0 && (t < -tolerance || t > reference.control_period + tolerance))
    reader.refuse(column, "the first row is at t = " + number_text(t) + " s; a trial's log starts at its start (0 <= t <= one control period, " +
                              number_text(reference.control_period) + " s)");
  if (row > 0 && !(t > previous))
    reader.refuse(column, "t = " + number_text(t) + " s does not come after the previous row's " + number_text(previous) + " s");
  if (t > reference.time_limit + 0.5 * reference.control_period + tolerance)
    reader.refuse(column, "t = " + number_text(t) + " s is past the trial's time limit " + number_text(reference.time_limit) + " s");
}

}  // namespace

ExecutedTrial parse_executed_trial(std::string_view text, const std::string& where, const TrialReference& reference,
                                   const std::string& trial_id) {
  const std::vector<Line> lines = lines_of(text);
  std::size_t first = 0;
  ExecutedTrial log;
  log.trial_id = read_trial_id(lines, first, where);
  if (log.trial_id != trial_id)
    throw LogRefused(where + ": the log is of trial '" + log.trial_id + "', not of the trial asked for ('" + trial_id + "')");
  if (first >= lines.size()) throw LogRefused(where + ": no header line after the trial id");
  const std::vector<std::string_view> header = split_fields(lines[first].text);
  const LogColumns columns(header, reference, where, lines[first].number);
  for (const auto& c : columns.task_errors) log.task_error_columns.push_back(c.name);
  std::vector<std::vector<double>> errors;
  for (std::size_t i = first + 1; i < lines.size(); ++i) {
    if (lines[i].text.starts_with('#')) continue;
    const std::vector<std::string_view> fields = split_fields(lines[i].text);
    if (fields.size() != header.size())
      throw LogRefused(where + ": line " + std::to_string(lines[i].number) + " has " + std::to_string(fields.size()) +
                       " fields; the header has " + std::to_string(header.size()) + " (a line cut short?)");
    const RowReader row(fields, header, where, lines[i].number);
    ExecutedStep step;
    step.t = row.number(columns.t);
    check_time(step.t, log.steps.empty() ? 0.0 : log.steps.back().t, log.steps.size(), reference, row, columns.t);
    for (int a = 0; a < 3; ++a) step.actual(a) = row.number(columns.actual[a]);
    for (int a = 0; a < 3; ++a) step.goal_actual(a) = row.number(columns.goal_actual[a]);
    step.tau.resize(static_cast<Eigen::Index>(columns.tau.size()));
    for (std::size_t j = 0; j < columns.tau.size(); ++j) step.tau(static_cast<Eigen::Index>(j)) = row.number(columns.tau[j]);
    step.fell = row.flag(columns.fell);
    step.stopped = row.flag(columns.stopped);
    step.degraded = row.flag(columns.degraded);
    std::vector<double>& e = errors.emplace_back();
    for (const auto& c : columns.task_errors) e.push_back(row.number(c.index));
    log.steps.push_back(std::move(step));
  }
  if (log.steps.empty()) throw LogRefused(where + ": no rows after the header (a trial lasts at least one control step)");
  log.task_errors.resize(static_cast<Eigen::Index>(errors.size()), static_cast<Eigen::Index>(columns.task_errors.size()));
  for (std::size_t r = 0; r < errors.size(); ++r)
    for (std::size_t c = 0; c < errors[r].size(); ++c) log.task_errors(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = errors[r][c];
  return log;
}

ExecutedTrial read_executed_trial(const std::string& path, const TrialReference& reference, const std::string& trial_id) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LogRefused(path + ": the trial's log was not written (no such file, or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_executed_trial(text.str(), path, reference, trial_id);
}

TrialOutcome score_executed_trial(const Scenario& s, const TrialReference& reference, const ExecutedTrial& log,
                                  const std::string& where) {
  TrialOutcome outcome;
  outcome.omega = reference.omega;
  TrialScoring scoring(s, reference.geometry);
  const DrivenReference& scored = reference.scored();
  std::string ended_by;
  bool fell = false;
  for (const ExecutedStep& step : log.steps) {
    scoring.add_step({step.t, scored.sample(step.t).position, step.actual, step.goal_actual, &step.tau, step.degraded,
                      "the trial program's controller left its nominal mode"});
    if (step.fell || step.stopped) {
      fell = step.fell;
      ended_by = step.fell ? "fallen: reported by the trial program at t = " + number_text(step.t) + " s"
                           : "stopped: the trial program ended the trial at t = " + number_text(step.t) + " s";
      break;
    }
    if (scoring.goal_reached()) break;
  }
  const double last = log.steps.back().t;
  if (ended_by.empty() && !scoring.goal_reached() && last < reference.time_limit - reference.control_period - 1e-9 * (1.0 + reference.time_limit))
    throw LogRefused(where + ": the log ends at t = " + number_text(last) + " s, before the trial ended: the goal was not reached (error " +
                     number_text(scoring.goal_error()) + " m), no fall or stop is flagged, and the time limit is " +
                     number_text(reference.time_limit) + " s (a log cut short?)");
  scoring.finish(ended_by, fell, outcome);
  return outcome;
}

}  // namespace wbtune::scenario
