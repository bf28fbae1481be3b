#pragma once
// Who runs a trial. The optimisation loop (optim/) asks an executor for trial `index` at omega and
// gets its outcome (scenario::TrialOutcome) and its CSV logs under the trial's stem
// (STEM.csv, STEM_qpos.csv: common/trial_log_columns.hpp); it scores, logs and resumes the
// same way whoever ran it. Two executors:
//   InProcessExecutor  wbtune's own MuJoCo rollout in this process (scenario::TrialRunner::run);
//   CommandExecutor    a program outside wbtune (a real robot's bridge, another simulator, a
//                      user's loop) given the trial's reference in files and read back from the
//                      log it writes (command_executor.hpp).
// run() throws Interrupted (its partial files removed) when a stop is requested during the trial,
// and Error when the trial could not be run at all (the run then stops, keeping the trials
// before it; nothing of this one enters the optimiser).
#include "wbtune/scenario/fault_injection.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <Eigen/Core>

#include <string>

namespace wbtune::execution {

class TrialExecutor {
 public:
  virtual ~TrialExecutor() = default;
  virtual scenario::TrialOutcome run(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                                     const std::string& stem, const scenario::FaultInjection& fault) const = 0;
  // Running a trial again costs only computer time (a simulation): --resume then runs a logged
  // trial again when its CSV logs are missing. Never for a robot.
  virtual bool reruns_are_free() const = 0;
  // Faults can be forced into its trials (tests: scenario/fault_injection.hpp).
  virtual bool takes_faults() const = 0;
  // The route of trials run outside wbtune ("command", "function", "http"); empty for wbtune's
  // own rollout. Part of a run's identity (run.json), so --resume does not switch routes.
  virtual std::string route() const = 0;
};

class InProcessExecutor : public TrialExecutor {
 public:
  scenario::TrialOutcome run(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                             const std::string& stem, const scenario::FaultInjection& fault) const override;
  bool reruns_are_free() const override { return true; }
  bool takes_faults() const override { return true; }
  std::string route() const override { return {}; }
};

// The executor to use when none is given: the in-process one.
const TrialExecutor& in_process_executor();

// Removes STEM.csv and STEM_qpos.csv (a trial that is no result).
void remove_trial_logs(const std::string& stem);

}  // namespace wbtune::execution
