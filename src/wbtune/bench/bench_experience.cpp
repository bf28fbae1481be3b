// `wbtune bench experience [--family F] [--optimizer O] [--instances N] [--held-out M]
// [--budget B] [--seed S] [--out DIR] [--json]`: what experience buys on a problem family
// (evaluation/problem_family.hpp). The tuning range's instances run cold and fill an experience
// store (DIR/experience.sqlite, made anew); then every held-out instance runs
//   cold                  the optimiser alone,
//   warm                  warm-started from the whole store (experience/warm_start_optimizer.hpp),
//   recommended           one trial at the store's recommendation (what `recommend` prints),
// and the held-out instances whose first context value lies above the tuning instances' median
// run warm from only the tuning instances below it ("one end"), beside their cold runs.
// Trials to the first success count as in bench sample-efficiency (1 .. budget; a run without
// one counts budget + 1). Last, the model's time per warm iteration (add one trial, find the
// best omega) with 300 trials in it.
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/experience_runs.hpp"
#include "wbtune/evaluation/problem_family.hpp"
#include "wbtune/evaluation/sample_efficiency.hpp"
#include "wbtune/optim/experience_link.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace {

namespace ev = wbtune::evaluation;
namespace ex = wbtune::experience;
using Clock = std::chrono::steady_clock;

struct ExperienceBenchArgs {
  std::string family = "obstacle", optimizer = "bo", out;
  int instances = 8, held_out = 8, budget = 30;
  long long seed = 1;
  bool json = false;
};

struct Tally {
  std::vector<double> trials;  // to the first success, budget + 1 without one
  int successes = 0;
  void add(const wbtune::record::BenchmarkRun& run, int budget) {
    trials.push_back(run.trials_to_success ? *run.trials_to_success : budget + 1);
    successes += run.trials_to_success ? 1 : 0;
  }
  double median() const { return trials.empty() ? 0.0 : wbtune::cli::quantile(trials, 0.5); }
  double rate() const { return trials.empty() ? 0.0 : static_cast<double>(successes) / static_cast<double>(trials.size()); }
};

std::vector<ex::StoredTrial> stored(const wbtune::record::BenchmarkRun& run, const ev::ProblemInstance& instance, std::int64_t id) {
  std::vector<ex::StoredTrial> out;
  for (const wbtune::record::TrialRecord& t : run.trials)
    out.push_back(wbtune::optim::stored_trial(id, t, instance.scenario.context.values));
  return out;
}

// The model's time per warm iteration with `count` trials in it: the store's trials again at
// contexts moved by up to 2 % of their range, until there are that many.
double iteration_ms(const wbtune::scenario::TrialRunner& runner, std::vector<ex::StoredTrial> trials, std::size_t count, double& fit_s) {
  const std::size_t real = trials.size();
  const ex::ModelBoxes boxes = wbtune::optim::model_boxes(runner);
  for (std::size_t i = 0; trials.size() < count; ++i) {
    ex::StoredTrial copy = trials[i % real];
    for (std::size_t c = 0; c < copy.context.size(); ++c)
      copy.context[c] += 0.02 * (boxes.context_high(static_cast<Eigen::Index>(c)) - boxes.context_low(static_cast<Eigen::Index>(c))) *
                         (static_cast<double>((i * 7 + c * 3) % 11) / 10.0 - 0.5);
    trials.push_back(copy);
  }
  trials.resize(count);
  const auto fit_start = Clock::now();
  std::optional<ex::ContextualModel> model = wbtune::optim::experience_model(runner, trials);
  fit_s = std::chrono::duration<double>(Clock::now() - fit_start).count();
  const Eigen::VectorXd context = runner.scenario().context.values;
  std::vector<double> ms;
  for (int k = 0; k < 5; ++k) {
    const auto start = Clock::now();
    const ex::Recommendation r = model->best(context);
    model->add({r.omega, context, 0.05, false, false});
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return wbtune::cli::quantile(ms, 0.5);
}

void run(const ExperienceBenchArgs& a) {
  const ev::Family family = ev::family_from_name(a.family);
  const wbtune::scenario::Scenario base = wbtune::scenario::load_scenario(ev::default_family_scenario(family));
  const std::uint64_t seed = static_cast<std::uint64_t>(a.seed);
  const std::vector<ev::ProblemInstance> tuning = ev::generate_instances(family, base, ev::instance_stream_seed(seed, false), a.instances);
  const std::vector<ev::ProblemInstance> held = ev::generate_instances(family, base, ev::instance_stream_seed(seed, true), a.held_out);
  const wbtune::scenario::TrialRunner base_runner(base);
  std::optional<ex::ExperienceStore> store;
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    const std::filesystem::path file = std::filesystem::path(a.out) / "experience.sqlite";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file.string() + suffix);  // made anew each run
    store.emplace(ex::ExperienceStore::open(file.string(),
                                            wbtune::optim::store_identity(base_runner), ex::OpenMode::read_write));
  }
  std::vector<ex::StoredTrial> all, low_end;
  std::vector<double> first_context;
  Tally tuning_cold;
  for (const ev::ProblemInstance& instance : tuning) first_context.push_back(instance.scenario.context.values(0));
  const double median_context = wbtune::cli::quantile(first_context, 0.5);
  for (std::size_t k = 0; k < tuning.size(); ++k) {
    const wbtune::record::BenchmarkRun run = ev::run_benchmark(tuning[k], a.optimizer, a.budget, ev::run_seed(seed, false, static_cast<int>(k)));
    tuning_cold.add(run, a.budget);
    const std::int64_t id = store ? store->begin_run({tuning[k].scenario.name, a.optimizer, run.seed,
                                                      {tuning[k].scenario.context.values.data(), tuning[k].scenario.context.values.data() + tuning[k].scenario.context.values.size()}, ""})
                                  : static_cast<std::int64_t>(k + 1);
    for (const ex::StoredTrial& t : stored(run, tuning[k], id)) {
      all.push_back(t);
      if (t.context[0] <= median_context) low_end.push_back(t);
      if (store) store->append(t);
    }
    std::cout << "tuning " << tuning[k].scenario.name << ": first success " << (run.trials_to_success ? std::to_string(*run.trials_to_success) : "none") << "\n";
  }
  Tally cold, warm, one_end_cold, one_end_warm;
  int recommended_successes = 0;
  for (std::size_t k = 0; k < held.size(); ++k) {
    const std::uint64_t run_seed = ev::run_seed(seed, true, static_cast<int>(k));
    const wbtune::record::BenchmarkRun c = ev::run_benchmark(held[k], a.optimizer, a.budget, run_seed);
    const wbtune::record::BenchmarkRun w = ev::run_benchmark(held[k], a.optimizer, a.budget, run_seed, false, 1, false, ev::warm_start_with(all));
    cold.add(c, a.budget);
    warm.add(w, a.budget);
    const wbtune::scenario::TrialRunner runner(held[k].scenario);
    const ex::Recommendation r = wbtune::optim::experience_model(runner, all)->best(held[k].scenario.context.values);
    const bool recommended = runner.run(r.omega).success;
    recommended_successes += recommended ? 1 : 0;
    std::cout << "held-out " << held[k].scenario.name << ": cold " << c.trials.size() - 1 << " trials, warm " << w.trials.size() - 1
              << ", recommendation " << (recommended ? "succeeds" : "fails") << " (predicted " << r.success_probability << ")";
    if (held[k].scenario.context.values(0) > median_context) {
      const wbtune::record::BenchmarkRun e = ev::run_benchmark(held[k], a.optimizer, a.budget, run_seed, false, 1, false, ev::warm_start_with(low_end));
      one_end_cold.add(c, a.budget);
      one_end_warm.add(e, a.budget);
      std::cout << ", warm from the other end " << e.trials.size() - 1;
    }
    std::cout << "\n";
  }
  double fit_s = 0.0;
  const double per_iteration = iteration_ms(base_runner, all, 300, fit_s);

  wbtune::record::BenchFigures f;
  f.set("family", a.family);
  f.set("optimizer", a.optimizer);
  f.set("tuning_instances", a.instances);
  f.set("held_out_instances", a.held_out);
  f.set("experience_trials", all.size());
  f.set("tuning_cold_median_trials", tuning_cold.median());
  f.set("cold_median_trials", cold.median());
  f.set("cold_success_rate", cold.rate());
  f.set("warm_median_trials", warm.median());
  f.set("warm_success_rate", warm.rate());
  f.set("recommended_success_rate", held.empty() ? 0.0 : static_cast<double>(recommended_successes) / static_cast<double>(held.size()));
  f.set("one_end_instances", one_end_warm.trials.size());
  f.set("one_end_cold_median_trials", one_end_cold.median());
  f.set("one_end_warm_median_trials", one_end_warm.median());
  f.set("iteration_ms_300_trials", per_iteration);
  f.set("fit_s_300_trials", fit_s);
  wbtune::cli::print_bench_result(f, a.json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "experience", "a family's held-out instances cold, warm-started from the tuning range's runs, and from one end of it",
     [](CLI::App& app) {
       static ExperienceBenchArgs a;
       app.add_option("--family", a.family, "problem family (default obstacle)");
       app.add_option("--optimizer", a.optimizer, "benchmark optimiser (default bo)");
       app.add_option("--instances", a.instances, "tuning-range instances that fill the store (default 8)")->check(wbtune::cli::whole_number(1, 1000));
       app.add_option("--held-out", a.held_out, "held-out instances run cold and warm (default 8)")->check(wbtune::cli::whole_number(1, 1000));
       app.add_option("--budget", a.budget, "optimisation trials per run (default 30)")->check(wbtune::cli::whole_number(1, 1000));
       app.add_option("--seed", a.seed, "instance and run seed (default 1)");
       app.add_option("--out", a.out, "folder for the store (experience.sqlite); none: in memory only");
       app.add_flag("--json", a.json, "print the figures as one JSON object on the last line");
       app.callback([] { run(a); });
     }}};

}  // namespace
