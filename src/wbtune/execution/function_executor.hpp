#pragma once
// Trials run by a function of the caller's: the Python module's `optimize(..., run_trial=f)`,
// or any C++ caller that runs the robot itself. The function is given the trial's request
// (external_executor.hpp: the reference, its files already written) and answers with the
// executed log's text (its "# trial_id:" line may be left out), a refusal, or a timeout; it may
// throw, which ends the run (the Python module re-raises the Python exception). The log is read,
// scored and kept as for every route outside wbtune.
#include "wbtune/execution/external_executor.hpp"

#include <functional>

namespace wbtune::execution {

using TrialFunction = std::function<TrialAnswer(const TrialRequest&)>;

class FunctionExecutor : public ExternalExecutor {
 public:
  // `name` names the function in messages ("run_trial"). Throws Error for an empty function or attempts < 1.
  FunctionExecutor(TrialFunction function, std::string name, int attempts);
  std::string route() const override { return "function"; }

 protected:
  TrialAnswer attempt(const TrialRequest& request, int attempt) const override;
  std::string log_name(const TrialRequest& request) const override;

 private:
  TrialFunction function_;
  std::string name_;
};

}  // namespace wbtune::execution
