#include "wbtune/record/failed_trials.hpp"

#include "wbtune/record/json_fields.hpp"

namespace wbtune::record {
namespace {

void add(FailedTrialCounts& counts, TrialFailure kind) {
  if (kind == TrialFailure::Fall) ++counts.falls;
  if (kind == TrialFailure::QpFailure) ++counts.qp_failures;
  if (kind == TrialFailure::Other) ++counts.other_failures;
}

nlohmann::json counts_json(const FailedTrialCounts& c) {
  return {{"falls", c.falls}, {"qp_failures", c.qp_failures}, {"other_failures", c.other_failures}};
}

FailedTrialCounts counts_from(const JsonFields& f) {
  return {f.integer("falls"), f.integer("qp_failures"), f.integer("other_failures")};
}

}  // namespace

TrialFailure trial_failure(const TrialRecord& trial) {
  if (trial.fell) return TrialFailure::Fall;
  if (!trial.failure) return TrialFailure::None;
  if (trial.failure->find("qp_failure:") != std::string::npos) return TrialFailure::QpFailure;
  return TrialFailure::Other;
}

RunFailedTrials count_failed_trials(const std::vector<TrialRecord>& trials, std::optional<int> trials_to_success) {
  RunFailedTrials counts;
  for (const TrialRecord& t : trials) {
    if (t.trial < 1) continue;  // trial 0 is the nominal one, not the optimiser's
    const TrialFailure kind = trial_failure(t);
    add(counts.over_run, kind);
    if (!trials_to_success || t.trial < *trials_to_success) add(counts.before_first_success, kind);
  }
  return counts;
}

nlohmann::json to_json(const RunFailedTrials& counts) {
  return {{"before_first_success", counts_json(counts.before_first_success)}, {"over_run", counts_json(counts.over_run)}};
}

RunFailedTrials run_failed_trials_from_json(const nlohmann::json& j, const std::string& where, const std::string& path) {
  const JsonFields f(j, where, path);
  return {counts_from(f.object("before_first_success")), counts_from(f.object("over_run"))};
}

}  // namespace wbtune::record
