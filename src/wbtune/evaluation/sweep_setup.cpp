#include "wbtune/evaluation/sweep_setup.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/instance_check.hpp"
#include "wbtune/evaluation/experience_runs.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <set>

namespace wbtune::evaluation {

namespace fs = std::filesystem;

namespace {

// The overrides are merged into BO's settings block, so they must be one JSON object.
void check_bo_overrides(const std::string& text) {
  if (text.empty()) return;
  nlohmann::json overrides;
  try {
    overrides = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error("--bo-overrides is not JSON: " + text + " (" + e.what() + ")");
  }
  if (!overrides.is_object()) throw Error("--bo-overrides must be a JSON object, got " + overrides.dump());
}

// The base scenario with the options' failure cost and BO overrides.
scenario::Scenario base_scenario(const SampleEfficiencyOptions& options) {
  const std::string scenario_file = options.scenario_file.empty() ? default_family_scenario(options.family) : options.scenario_file;
  scenario::Scenario base = scenario::load_scenario(scenario_file);
  if (options.failure_cost) {
    if (!std::isfinite(*options.failure_cost) || !(*options.failure_cost > 0.0))
      throw Error("--failure-cost must be a finite value > 0, got " + number_text(*options.failure_cost));
    base.termination.failure_cost = *options.failure_cost;
  }
  if (!options.bo_overrides.empty()) {
    try {
      base.optimisation.optimizer = optimizers::with_settings_patch(base.optimisation.optimizer, "bo", options.bo_overrides);
    } catch (const Error& e) {
      throw Error(std::string("--bo-overrides: ") + e.what());
    }
  }
  return base;
}

}  // namespace

void check_options(const SampleEfficiencyOptions& o) {
  if (o.instances < 1) throw Error("--instances must be >= 1, got " + std::to_string(o.instances));
  if (o.budget < 1) throw Error("--budget must be >= 1, got " + std::to_string(o.budget));
  if (o.batch < 1 || o.batch > o.budget)
    throw Error("--batch must be in [1, --budget " + std::to_string(o.budget) + "], got " + std::to_string(o.batch));
  if (o.jobs < 1) throw Error("--jobs must be >= 1, got " + std::to_string(o.jobs));
  if (o.repeats < 1 || o.repeats > kMaxRepeats)
    throw Error("--repeats must be in [1, " + std::to_string(kMaxRepeats) + "], got " + std::to_string(o.repeats));
  if (o.optimizers.empty()) throw Error("--optimizers: no optimiser given");
  std::set<std::string> seen;
  for (const std::string& name : o.optimizers) {
    check_benchmark_optimizer(name);
    if (!seen.insert(name).second) throw Error("--optimizers: '" + name + "' is given twice");
  }
  if (o.check_levels != 0 && o.check_levels < 2)
    throw Error("--check-levels must be >= 2 (or 0 for the family's default), got " + std::to_string(o.check_levels));
  check_bo_overrides(o.bo_overrides);
  if (o.out_dir.empty()) throw Error("no output directory given (--out DIR)");
}

void make_out_dir(const SampleEfficiencyOptions& o) {
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir)) throw Error(o.out_dir + ": cannot create the output directory (" + ec.message() + ")");
}

Sweep prepare_sweep(const SampleEfficiencyOptions& options) {
  Sweep sweep;
  sweep.base = base_scenario(options);
  {  // an optimiser that cannot run on this family (the paper's grid beyond ~8 variables) is refused now
    const scenario::TrialRunner runner(sweep.base);
    for (const std::string& name : options.optimizers) check_optimizer_fits(runner, name);
  }
  check_experience_stores(sweep.base, options.learn_into, options.warm_from);
  sweep.instances = generate_instances(options.family, sweep.base, instance_stream_seed(options.seed, options.held_out), options.instances);
  sweep.levels = options.check_levels ? options.check_levels : check_levels(options.family);
  if (options.check_levels && check_levels(options.family) == 0)
    throw Error("--check-levels " + std::to_string(options.check_levels) + ": the " + family_name(options.family) +
                " family checks its instances with witness omegas, not a grid");
  return sweep;
}

}  // namespace wbtune::evaluation
