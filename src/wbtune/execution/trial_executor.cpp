#include "wbtune/execution/trial_executor.hpp"

#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"

#include <filesystem>

namespace wbtune::execution {

void remove_trial_logs(const std::string& stem) {
  std::error_code ignored;
  std::filesystem::remove(stem + ".csv", ignored);
  std::filesystem::remove(stem + "_qpos.csv", ignored);
}

scenario::TrialOutcome InProcessExecutor::run(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, int index,
                                              const std::string& stem, const scenario::FaultInjection& fault) const {
  scenario::TrialLogFiles logs;
  logs.series_csv = stem + ".csv";
  logs.qpos_csv = stem + "_qpos.csv";
  scenario::TrialOutcome outcome = scenario::run_with_fault(runner, omega, logs, fault);
  if (outcome.interrupted) {  // no result: nothing of it stays in the folder, --resume runs it again
    remove_trial_logs(stem);
    throw Interrupted("interrupted during trial " + std::to_string(index) + " at t = " + number_text(outcome.sim_time) +
                      " s (continue with --resume)");
  }
  return outcome;
}

const TrialExecutor& in_process_executor() {
  static const InProcessExecutor executor;
  return executor;
}

}  // namespace wbtune::execution
