#pragma once
// A trial run outside wbtune, whatever carries it there: a command (command_executor.hpp), a
// function of the caller's (function_executor.hpp: the Python module's run_trial), a robot
// computer over HTTP (serve/). The steps are the same for all, and live here once:
//   1. the trial's reference is computed (scenario::TrialRunner::reference) and written next to
//      the trial's logs (reference_files.hpp: STEM_reference.json, STEM_reference.csv);
//   2. the route is asked for the executed log (attempt()): its text, or why there is none,
//      or that the time for it ran out;
//   3. the text is read strictly and scored exactly as wbtune's own rollout
//      (scenario/executed_trial.hpp); it is kept as STEM_executed.csv and, in wbtune's trial
//      log form, STEM.csv (executed_series.hpp), with the qpos log as STEM_qpos.csv when the
//      route gave one;
//   4. a refused attempt (no log, a program that failed, a log refused) is kept aside as
//      STEM_executed.refused-K.csv and the route is asked again, up to `attempts` times in all;
//      then the run stops with an Error naming the trial and the last reason (the trials before
//      it are kept: continue with --resume). Nothing of a refused attempt enters the optimiser;
//   5. a route whose time ran out gives a failed trial, "timeout: ...", scored at the failure cost;
//   6. a stop request during an attempt is Interrupted, the trial dropped (--resume runs it again).
#include "wbtune/execution/reference_files.hpp"
#include "wbtune/execution/trial_executor.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace wbtune::execution {

// What a route is given for one trial.
struct TrialRequest {
  int index = 0;
  std::string trial_id;
  std::string stem;
  TrialFiles files;
  const scenario::TrialRunner* runner = nullptr;
  scenario::TrialReference reference;
  nlohmann::json reference_json;  // the content of files.reference_json
  std::string reference_csv;      // the content of files.reference_csv
};

// What one attempt gave.
struct TrialAnswer {
  enum class Kind { Log, Refused, TimedOut };
  Kind kind = Kind::Refused;
  std::string log_text;  // Log: the executed log (CSV; its "# trial_id:" line may be left out: the answer is this trial's)
  std::string qpos_text; // Log: the scene's qpos log, or empty
  std::string why;       // Refused / TimedOut: in words
  double wall_s = 0.0;   // the route's time for the trial
  static TrialAnswer refused(std::string why, double wall_s = 0.0) { return {Kind::Refused, {}, {}, std::move(why), wall_s}; }
};

class ExternalExecutor : public TrialExecutor {
 public:
  // Throws Error for attempts < 1.
  explicit ExternalExecutor(int attempts);

  scenario::TrialOutcome run(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                             const std::string& stem, const scenario::FaultInjection& fault) const final;
  bool reruns_are_free() const override { return false; }
  bool takes_faults() const override { return false; }
  int attempts() const { return attempts_; }

 protected:
  // Attempt `attempt` (1-based) of the trial. Throws Interrupted on a stop request.
  virtual TrialAnswer attempt(const TrialRequest& request, int attempt) const = 0;
  // Where the log is, for messages ("FILE", "the log run_trial returned for trial N").
  virtual std::string log_name(const TrialRequest& request) const = 0;
  // Told of every attempt's verdict: the outcome, or why the log was refused (serve answers its client with it).
  virtual void on_verdict(const TrialRequest&, const scenario::TrialOutcome*, const std::string& /*refusal*/) const {}

 private:
  int attempts_;
};

// The request of trial `index` at omega: reference computed, its files written under the stem.
TrialRequest make_trial_request(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index, const std::string& stem);

// The log text with its "# trial_id: ID" line first when it has none (a function's or a
// request's answer is the asked trial's); unchanged when it has one (then it is checked).
std::string with_trial_id(const std::string& log_text, const std::string& trial_id);

}  // namespace wbtune::execution
