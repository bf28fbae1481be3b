#include "wbtune/evaluation/experience_runs.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/experience/warm_start_optimizer.hpp"
#include "wbtune/optim/experience_link.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <map>
#include <mutex>

namespace wbtune::evaluation {

namespace {

const std::string kSuffix = kWarmSuffix;

// The store's trials, read once per process and problem (a sweep's worker runs many items); a
// problem the store is not of is refused each time it asks.
const std::vector<experience::StoredTrial>& store_trials(const std::string& store, const scenario::TrialRunner& runner) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, std::vector<experience::StoredTrial>> read;
  const std::lock_guard<std::mutex> lock(mutex);
  const experience::StoreIdentity identity = optim::store_identity(runner);
  const std::pair<std::string, std::string> key{store, identity.scenario_hash};
  auto found = read.find(key);
  if (found == read.end())
    found = read.emplace(key, experience::ExperienceStore::open(store, identity, experience::OpenMode::read_only).trials()).first;
  return found->second;
}

std::unique_ptr<optimizers::Optimizer> warm(std::unique_ptr<optimizers::Optimizer> inner, const scenario::TrialRunner& runner,
                                            const std::vector<int>& axes, const std::vector<experience::StoredTrial>& trials) {
  std::optional<experience::ContextualModel> model = optim::experience_model(runner, trials);
  if (!model) return inner;
  std::vector<bool> reflected(static_cast<std::size_t>(runner.default_omega().size()), false);
  for (int axis : axes) reflected[static_cast<std::size_t>(axis)] = true;
  return std::make_unique<experience::WarmStartOptimizer>(std::move(inner), std::move(*model), runner.scenario().context.values,
                                                          experience::WarmStartSettings{}, reflected);
}

}  // namespace

bool is_warm_variant(const std::string& optimizer) {
  return optimizer.size() > kSuffix.size() && optimizer.compare(optimizer.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0;
}

std::string cold_optimizer(const std::string& optimizer) {
  return is_warm_variant(optimizer) ? optimizer.substr(0, optimizer.size() - kSuffix.size()) : optimizer;
}

std::vector<std::string> swept_optimizers(const std::vector<std::string>& optimizers, const std::string& warm_from) {
  std::vector<std::string> names = optimizers;
  if (!warm_from.empty())
    for (const std::string& name : optimizers) names.push_back(name + kSuffix);
  return names;
}

void check_experience_stores(const scenario::Scenario& base, const std::string& learn_into, const std::string& warm_from) {
  if (learn_into.empty() && warm_from.empty()) return;
  if (!learn_into.empty() && learn_into == warm_from)
    throw Error("--learn-into and --experience name the same store " + learn_into +
                ": the warm runs would learn from runs of the same sweep as they finish");
  const scenario::TrialRunner runner(base);
  if (!learn_into.empty())
    (void)experience::ExperienceStore::open(learn_into, optim::store_identity(runner), experience::OpenMode::read_write);
  if (!warm_from.empty() && !optim::experience_model(runner, store_trials(warm_from, runner)))
    throw Error("--experience " + warm_from + ": holds no trial with a goal error to learn from");
}

OptimizerWrap warm_start_from(const std::string& store) {
  return [store](std::unique_ptr<optimizers::Optimizer> inner, const scenario::TrialRunner& runner, const std::vector<int>& axes) {
    return warm(std::move(inner), runner, axes, store_trials(store, runner));
  };
}

OptimizerWrap warm_start_with(const std::vector<experience::StoredTrial>& trials) {
  return [&trials](std::unique_ptr<optimizers::Optimizer> inner, const scenario::TrialRunner& runner, const std::vector<int>& axes) {
    return warm(std::move(inner), runner, axes, trials);
  };
}

void learn_run(const std::string& store, const ProblemInstance& instance, const BenchmarkRun& run) {
  const scenario::TrialRunner runner(instance.scenario);
  experience::ExperienceStore s = experience::ExperienceStore::open(store, optim::store_identity(runner), experience::OpenMode::read_write);
  const Eigen::VectorXd& context = instance.scenario.context.values;
  const std::int64_t id = s.begin_run({instance.scenario.name + " " + run.optimizer + (run.repeat ? " repeat " + std::to_string(*run.repeat) : ""),
                                       run.optimizer, run.seed, {context.data(), context.data() + context.size()}, ""});
  for (const record::TrialRecord& trial : run.trials) s.append(optim::stored_trial(id, trial, context));
}

}  // namespace wbtune::evaluation
