#include "wbtune/execution/function_executor.hpp"

#include <chrono>

namespace wbtune::execution {

FunctionExecutor::FunctionExecutor(TrialFunction function, std::string name, int attempts)
    : ExternalExecutor(attempts), function_(std::move(function)), name_(std::move(name)) {
  if (!function_) throw Error(name_ + ": no function given");
}

TrialAnswer FunctionExecutor::attempt(const TrialRequest& request, int) const {
  const auto start = std::chrono::steady_clock::now();
  TrialAnswer answer = function_(request);
  if (answer.wall_s == 0.0) answer.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (answer.kind == TrialAnswer::Kind::Log) answer.log_text = with_trial_id(answer.log_text, request.trial_id);
  return answer;
}

std::string FunctionExecutor::log_name(const TrialRequest& request) const {
  return "the log " + name_ + " returned for trial " + std::to_string(request.index);
}

}  // namespace wbtune::execution
