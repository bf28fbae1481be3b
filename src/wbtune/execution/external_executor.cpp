#include "wbtune/execution/external_executor.hpp"

#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/common/trial_log_columns.hpp"
#include "wbtune/execution/executed_series.hpp"
#include "wbtune/io/atomic_file.hpp"
#include "wbtune/scenario/executed_trial.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

namespace wbtune::execution {

namespace fs = std::filesystem;

namespace {

void remove_file(const std::string& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

// The log as it came, kept beside the trial: accepted as STEM_executed.csv, refused (or cut
// off by a timeout) as STEM_executed.refused-K.csv / .timed-out.csv.
void keep_text(const std::string& path, const std::string& text) {
  if (!text.empty()) io::write_file_atomically(path, text);
}

scenario::TrialOutcome timed_out(const TrialRequest& request, const TrialAnswer& answer) {
  scenario::TrialOutcome outcome;
  outcome.omega = request.reference.omega;
  outcome.goal = request.reference.geometry.goal;
  outcome.goal_error = std::nan("");
  outcome.failure = "timeout: " + answer.why;
  outcome.wall_time = answer.wall_s;
  io::write_file_atomically(request.stem + ".csv", empty_series_csv(request.reference));
  remove_file(request.stem + "_qpos.csv");
  return outcome;
}

void keep_accepted(const TrialRequest& request, const TrialAnswer& answer, const scenario::ExecutedTrial& log,
                   const scenario::TrialOutcome& outcome) {
  if (answer.log_text.size() && !fs::exists(request.files.log)) keep_text(request.files.log, answer.log_text);
  io::write_file_atomically(request.stem + ".csv", executed_series_csv(request.reference, log, outcome.sums.steps));
  std::error_code ec;
  if (!answer.qpos_text.empty()) io::write_file_atomically(request.stem + "_qpos.csv", answer.qpos_text);
  else if (fs::exists(request.files.qpos, ec)) fs::rename(request.files.qpos, request.stem + "_qpos.csv", ec);
  else remove_file(request.stem + "_qpos.csv");
}

// A refused log is kept aside, under the attempt's number, for the user to look at.
void keep_refused(const TrialRequest& request, const TrialAnswer& answer, const std::string& suffix) {
  const std::string kept = request.stem + "_executed." + suffix + ".csv";
  std::error_code ec;
  if (fs::exists(request.files.log, ec)) fs::rename(request.files.log, kept, ec);
  else keep_text(kept, answer.log_text);
  remove_file(request.files.qpos);
}

}  // namespace

ExternalExecutor::ExternalExecutor(int attempts) : attempts_(attempts) {
  if (attempts_ < 1) throw Error("--trial-attempts " + std::to_string(attempts_) + ": expected at least 1");
}

TrialRequest make_trial_request(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index, const std::string& stem) {
  TrialRequest r;
  r.index = index;
  r.trial_id = trial_id(index, omega);
  r.stem = stem;
  r.files = trial_files(stem);
  r.runner = &runner;
  r.reference = runner.reference(omega);
  r.reference_json = reference_json(r.reference, index, r.trial_id, runner.scenario().file, r.files);
  r.reference_csv = reference_csv_text(r.reference);
  io::write_file_atomically(r.files.reference_csv, r.reference_csv);
  io::write_file_atomically(r.files.reference_json, r.reference_json.dump(2) + "\n");
  return r;
}

std::string with_trial_id(const std::string& log_text, const std::string& trial_id) {
  const std::string_view marker = trial_log::kTrialIdComment.substr(0, trial_log::kTrialIdComment.size() - 1);
  if (log_text.find(marker) != std::string::npos) return log_text;
  return std::string(trial_log::kTrialIdComment) + trial_id + "\n" + log_text;
}

scenario::TrialOutcome ExternalExecutor::run(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                                             const std::string& stem, const scenario::FaultInjection&) const {
  const TrialRequest request = make_trial_request(runner, omega, index, stem);
  std::string last_refusal;
  for (int k = 1; k <= attempts_; ++k) {
    remove_file(request.files.log);
    remove_file(request.files.qpos);
    const TrialAnswer answer = attempt(request, k);
    if (answer.kind == TrialAnswer::Kind::TimedOut) {
      keep_refused(request, answer, "timed-out");
      scenario::TrialOutcome outcome = timed_out(request, answer);
      on_verdict(request, &outcome, {});
      return outcome;
    }
    std::string refusal = answer.why;
    if (answer.kind == TrialAnswer::Kind::Log) {
      const std::string where = log_name(request);
      try {
        const scenario::ExecutedTrial log = scenario::parse_executed_trial(answer.log_text, where, request.reference, request.trial_id);
        scenario::TrialOutcome outcome = scenario::score_executed_trial(runner.scenario(), request.reference, log, where);
        outcome.wall_time = answer.wall_s;
        keep_accepted(request, answer, log, outcome);
        on_verdict(request, &outcome, {});
        return outcome;
      } catch (const scenario::LogRefused& e) {
        refusal = e.what();
      }
    }
    keep_refused(request, answer, "refused-" + std::to_string(k));
    on_verdict(request, nullptr, refusal);
    last_refusal = refusal;
    std::cerr << "trial " << index << ": attempt " << k << " of " << attempts_ << " refused: " << refusal
              << (k < attempts_ ? "; running the trial again" : "") << std::endl;
  }
  throw Error("trial " + std::to_string(index) + ": the log was refused " + std::to_string(attempts_) + " time" +
              (attempts_ == 1 ? "" : "s") + "; the last time: " + last_refusal +
              " (the trials before it are kept: continue with --resume)");
}

}  // namespace wbtune::execution
