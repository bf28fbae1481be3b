#include "wbtune/bo/failure_imputation.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <limits>

namespace wbtune::bo {

namespace {
const EnumNames<FailureImputation>& failure_imputation_names() {
  static const EnumNames<FailureImputation> names{{FailureImputation::none, "none"},
                                                  {FailureImputation::worst_success, "worst_success"}};
  return names;
}
}  // namespace

std::string to_string(FailureImputation value) { return failure_imputation_names().name(value); }

FailureImputation failure_imputation_from_string(const std::string& name) {
  return failure_imputation_names().parse(name, "bo settings: failures");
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
