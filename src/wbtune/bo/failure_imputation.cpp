#include "wbtune/bo/failure_imputation.hpp"

#include "wbtune/common/error.hpp"

#include <algorithm>
#include <limits>

namespace wbtune::bo {

std::string to_string(FailureImputation rule) { return rule == FailureImputation::none ? "none" : "worst_success"; }

FailureImputation failure_imputation_from_string(const std::string& name) {
  if (name == "none") return FailureImputation::none;
  if (name == "worst_success") return FailureImputation::worst_success;
  throw Error("bo settings: failures '" + name + "' is unknown; expected none or worst_success");
}

std::vector<double> imputed_costs(const std::vector<double>& costs, const std::vector<bool>& failed, FailureImputation rule) {
  if (costs.size() != failed.size())
    throw Error("bo: " + std::to_string(costs.size()) + " costs but " + std::to_string(failed.size()) + " failure flags");
  if (rule == FailureImputation::none) return costs;
  double worst = -std::numeric_limits<double>::infinity();
  bool any_success = false;
  for (std::size_t i = 0; i < costs.size(); ++i) {
    if (failed[i]) continue;
    worst = std::max(worst, costs[i]);
    any_success = true;
  }
  if (!any_success) return costs;
  std::vector<double> result = costs;
  for (std::size_t i = 0; i < result.size(); ++i)
    if (failed[i]) result[i] = worst;
  return result;
}

}  // namespace wbtune::bo
