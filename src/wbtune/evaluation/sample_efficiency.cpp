#include "wbtune/evaluation/sample_efficiency.hpp"

#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/instance_check.hpp"
#include "wbtune/parallel/mpi_pool.hpp"
#include "wbtune/parallel/process_pool.hpp"
#include "wbtune/evaluation/run_statistics.hpp"
#include "wbtune/evaluation/summary_files.hpp"
#include "wbtune/io/file_hash.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>

namespace wbtune::evaluation {

// The worker processes and MPI ranks a sweep is spread over (parallel/).
using parallel::in_item_order;
using parallel::JobDone;
using parallel::MpiWorld;
using parallel::run_in_processes;

namespace fs = std::filesystem;

namespace {

// Appends one JSON line per call and flushes it, so a killed benchmark keeps what finished.
class JsonLines {
 public:
  explicit JsonLines(const fs::path& file) : file_(file), out_(file, std::ios::trunc) {
    if (!out_) throw Error(file_.string() + ": cannot write");
  }
  void append(const nlohmann::json& line) {
    out_ << line.dump() << "\n";
    out_.flush();
    if (!out_) throw Error(file_.string() + ": write failed");
  }

 private:
  fs::path file_;
  std::ofstream out_;
};

void check_options(const SampleEfficiencyOptions& o) {
  if (o.instances < 1) throw Error("--instances must be >= 1, got " + std::to_string(o.instances));
  if (o.budget < 1) throw Error("--budget must be >= 1, got " + std::to_string(o.budget));
  if (o.batch < 1 || o.batch > o.budget)
    throw Error("--batch must be in [1, --budget " + std::to_string(o.budget) + "], got " + std::to_string(o.batch));
  if (o.jobs < 1) throw Error("--jobs must be >= 1, got " + std::to_string(o.jobs));
  if (o.optimizers.empty()) throw Error("--optimizers: no optimiser given");
  std::set<std::string> seen;
  for (const std::string& name : o.optimizers) {
    check_benchmark_optimizer(name);
    if (!seen.insert(name).second) throw Error("--optimizers: '" + name + "' is given twice");
  }
  if (o.check_levels != 0 && o.check_levels < 2)
    throw Error("--check-levels must be >= 2 (or 0 for the family's default), got " + std::to_string(o.check_levels));
  if (o.out_dir.empty()) throw Error("no output directory given (--out DIR)");
}

void make_out_dir(const SampleEfficiencyOptions& o) {
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir)) throw Error(o.out_dir + ": cannot create the output directory (" + ec.message() + ")");
}

void write_json(const fs::path& file, const nlohmann::json& j) {
  std::ofstream out(file, std::ios::trunc);
  out << std::setw(2) << j << "\n";
  if (!out) throw Error(file.string() + ": cannot write");
}

// The job a child process runs may throw anything; make sure its result says which job it was.
BenchmarkRun failed_run(int instance, const std::string& optimizer, std::uint64_t seed, int budget, const nlohmann::json& result) {
  BenchmarkRun run;
  run.instance = instance;
  run.optimizer = optimizer;
  run.seed = seed;
  run.budget = budget;
  run.end_reason = "error";
  run.error = result.value("error", std::string("unknown error"));
  return run;
}

// Checks of an earlier run, by the key check_key() gives; lines without one are ignored.
std::map<std::string, InstanceCheck> earlier_checks(const std::string& file) {
  std::map<std::string, InstanceCheck> checks;
  if (file.empty()) return checks;
  std::ifstream in(file);
  if (!in) throw Error("--reuse-checks: cannot read " + file);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (!j.contains("check_key") || j.value("reason", "").rfind("dropped: the check could not run", 0) == 0) continue;
      checks[j.at("check_key").get<std::string>()] = check_from_json(j);
    } catch (const std::exception& e) {
      throw Error("--reuse-checks: " + file + " line " + std::to_string(number) + " is not a check (" + e.what() + ")");
    }
  }
  return checks;
}

// FNV-1a (64 bit) of the scenario file's text: an edited file never reuses an old check.
std::string file_fingerprint(const std::string& file) {
  std::ostringstream text;
  text << std::hex << io::fnv1a_of_file(file).value_or(0xcbf29ce484222325ULL);  // unreadable: the hash of nothing
  return text.str();
}

std::string check_key(const std::string& scenario_file, const std::string& fingerprint, const nlohmann::json& parameters,
                      int levels) {
  return nlohmann::json{{"scenario_file", scenario_file}, {"fnv1a", fingerprint}, {"parameters", parameters}, {"levels", levels}}
      .dump();
}

// The sweep every rank builds from the same options: the base scenario, the instances, the
// grid levels of the checks. Deterministic, so any process can compute any item.
struct Sweep {
  scenario::Scenario base;
  std::vector<ProblemInstance> instances;
  int levels = 0;
};

Sweep prepare_sweep(const SampleEfficiencyOptions& options) {
  Sweep sweep;
  const std::string scenario_file = options.scenario_file.empty() ? default_family_scenario(options.family) : options.scenario_file;
  sweep.base = scenario::load_scenario(scenario_file);
  scenario::Scenario& base = sweep.base;
  if (options.failure_cost) {
    if (!std::isfinite(*options.failure_cost) || !(*options.failure_cost > 0.0))
      throw Error("--failure-cost must be a finite value > 0, got " + number_text(*options.failure_cost));
    base.termination.failure_cost = *options.failure_cost;
  }
  if (!options.bo_overrides.is_null()) {
    if (!options.bo_overrides.is_object()) throw Error("--bo-overrides must be a JSON object, got " + options.bo_overrides.dump());
    try {
      base.optimisation.optimizer = optimizers::with_settings_patch(base.optimisation.optimizer, "bo", options.bo_overrides.dump());
    } catch (const Error& e) {
      throw Error(std::string("--bo-overrides: ") + e.what());
    }
  }
  {  // an optimiser that cannot run on this family (the paper's grid beyond ~8 variables) is refused now
    const scenario::TrialRunner runner(base);
    for (const std::string& name : options.optimizers) check_optimizer_fits(runner, name);
  }
  sweep.instances = generate_instances(options.family, base, instance_stream_seed(options.seed, options.held_out), options.instances);
  sweep.levels = options.check_levels ? options.check_levels : check_levels(options.family);
  if (options.check_levels && check_levels(options.family) == 0)
    throw Error("--check-levels " + std::to_string(options.check_levels) + ": the " + family_name(options.family) +
                " family checks its instances with witness omegas, not a grid");
  return sweep;
}

// Work items are JSON descriptions, so they can be sent to another process:
//   {"kind": "check", "instance": i, "parameters": ...}
//   {"kind": "run", "instance": i, "parameters": ..., "optimizer": name, "seed": s}
// The parameters let a process that generated a different instance i refuse the item.
nlohmann::json check_item(const Sweep& sweep, int i) {
  return {{"kind", "check"}, {"instance", i}, {"parameters", sweep.instances[static_cast<std::size_t>(i)].parameters}};
}

nlohmann::json run_item(const Sweep& sweep, int i, const std::string& optimizer, std::uint64_t seed) {
  nlohmann::json item = check_item(sweep, i);
  item["kind"] = "run";
  item["optimizer"] = optimizer;
  item["seed"] = seed;
  return item;
}

nlohmann::json compute_item(const Sweep& sweep, const SampleEfficiencyOptions& options, const nlohmann::json& item) {
  const int i = item.at("instance").get<int>();
  if (i < 0 || i >= static_cast<int>(sweep.instances.size()))
    throw Error("work item for instance " + std::to_string(i) + ", but this process generated " +
                std::to_string(sweep.instances.size()) + " instances");
  const ProblemInstance& instance = sweep.instances[static_cast<std::size_t>(i)];
  if (item.at("parameters") != instance.parameters)
    throw Error("instance " + std::to_string(i) + " differs from the one rank 0 generated (" + instance.parameters.dump() +
                " here, " + item.at("parameters").dump() + " there): is the scenario file the same on every host?");
  const std::string kind = item.at("kind").get<std::string>();
  if (kind == "check") return to_json(check_instance(instance, sweep.levels));
  if (kind == "run")
    return to_json(run_benchmark(instance, item.at("optimizer").get<std::string>(), options.budget,
                                 item.at("seed").get<std::uint64_t>(), options.full_budget, options.batch));
  throw Error("unknown work item kind '" + kind + "'");
}

// A result as JSON: the job's value, or {"error": ...} when it failed.
using JsonDone = std::function<void(int index, const nlohmann::json& result)>;

// The pool moves texts (parallel/): the JSON results of compute_item, dumped in the worker.
JobDone json_done(JsonDone on_done) {
  return [on_done = std::move(on_done)](int index, const parallel::JobResult& result) {
    on_done(index, result.ok() ? nlohmann::json::parse(result.value) : nlohmann::json{{"error", result.error}});
  };
}

std::vector<std::string> texts(const std::vector<nlohmann::json>& items) {
  std::vector<std::string> out;
  for (const nlohmann::json& item : items) out.push_back(item.dump());
  return out;
}

// Computes items (in worker processes or on MPI ranks) and hands the results to on_done in
// item order.
using Spread = std::function<void(const std::string& name, const std::vector<nlohmann::json>& items, const JsonDone& on_done)>;

// 1. Checks: the nominal trial must fail, some grid point must succeed. Returns one per instance.
std::vector<InstanceCheck> run_checks(const Sweep& sweep, const SampleEfficiencyOptions& options, const Spread& spread) {
  const std::vector<ProblemInstance>& instances = sweep.instances;
  std::ostream* progress = options.progress;
  std::vector<InstanceCheck> checks(instances.size());
  const std::map<std::string, InstanceCheck> earlier = earlier_checks(options.reuse_checks);
  JsonLines log(fs::path(options.out_dir) / "instances.jsonl");
  const std::string fingerprint = file_fingerprint(sweep.base.file);
  auto key_of = [&](int i) { return check_key(sweep.base.file, fingerprint, instances[static_cast<std::size_t>(i)].parameters, sweep.levels); };
  auto keep = [&](int i, InstanceCheck check, const std::string& how) {
    check.instance = i;
    checks[static_cast<std::size_t>(i)] = check;
    nlohmann::json line = to_json(check);
    line["parameters"] = instances[static_cast<std::size_t>(i)].parameters;
    line["check_key"] = key_of(i);
    log.append(line);
    if (progress)
      *progress << "check instance " << i << " " << instances[static_cast<std::size_t>(i)].parameters.dump() << ": "
                << check.reason << " (" << std::fixed << std::setprecision(1) << check.wall_s << " s" << how << ")" << std::endl;
  };
  std::vector<int> to_run;
  std::vector<nlohmann::json> items;
  for (int i = 0; i < static_cast<int>(instances.size()); ++i) {
    const auto found = earlier.find(key_of(i));
    if (found != earlier.end()) {
      keep(i, found->second, ", reused");
    } else {
      to_run.push_back(i);
      items.push_back(check_item(sweep, i));
    }
  }
  spread("check", items, [&](int k, const nlohmann::json& result) {
    InstanceCheck check;
    if (result.contains("error"))
      check.reason = "dropped: the check could not run (" + result["error"].get<std::string>() + ")";
    else
      check = check_from_json(result);
    keep(to_run[static_cast<std::size_t>(k)], check, "");
  });
  return checks;
}

void print_run(std::ostream& progress, const BenchmarkRun& run) {
  progress << "run " << std::setw(10) << std::left << run.optimizer << std::right << " instance " << run.instance << ": ";
  if (!run.error.empty())
    progress << "ERROR " << run.error;
  else if (run.trials_to_success)
    progress << "success at trial " << *run.trials_to_success;
  else
    progress << "no success in " << run.trials.size() - 1 << " trials (" << run.end_reason << ")";
  progress << " (" << std::fixed << std::setprecision(1) << run.wall_s << " s)" << std::endl;
}

// 2. Runs: every optimiser on every valid instance, the same seed for all on one instance.
std::map<std::string, std::vector<BenchmarkRun>> run_runs(const Sweep& sweep, const SampleEfficiencyOptions& options,
                                                          const std::vector<int>& valid, const Spread& spread) {
  std::vector<nlohmann::json> items;
  for (int instance : valid)
    for (const std::string& optimizer : options.optimizers)
      items.push_back(run_item(sweep, instance, optimizer, run_seed(options.seed, options.held_out, instance)));
  std::map<std::string, std::vector<BenchmarkRun>> runs;
  JsonLines log(fs::path(options.out_dir) / "runs.jsonl");
  spread("run", items, [&](int j, const nlohmann::json& result) {
    const nlohmann::json& item = items[static_cast<std::size_t>(j)];
    const std::string optimizer = item.at("optimizer").get<std::string>();
    const BenchmarkRun run = result.contains("error") ? failed_run(item.at("instance").get<int>(), optimizer,
                                                                   item.at("seed").get<std::uint64_t>(), options.budget, result)
                                                      : run_from_json(result);
    log.append(to_json(run));
    runs[optimizer].push_back(run);
    if (options.progress) print_run(*options.progress, run);
  });
  return runs;
}

// The rules summary.json states, in words.
nlohmann::json summary_rules(const SampleEfficiencyOptions& options, int levels) {
  return {
      {"trials",
       "trial 0 is the nominal trial (as in wbtune optimize); trials_to_success is the index of the first successful "
       "optimisation trial, 1..budget"},
      {"median",
       "runs without a success within the budget count as more than the budget (+infinity): the median and quartiles are "
       "over all runs and are null when they fall on such runs"},
      {"stop",
       std::string(options.full_budget ? "a run uses its whole budget" : "a run ends at its first success") +
           "; BO's confidence and iteration stops are disabled; CMA-ES or NLopt end a run early only when they cannot "
           "propose another point"},
      {"batch",
       options.batch > 1
           ? "the optimisers propose " + std::to_string(options.batch) +
                 " points at a time, as optimize --parallel " + std::to_string(options.batch) +
                 " would (the nominal trial with what is proposed beside it, then batches; CMA-ES within a generation, "
                 "NLopt one at a time), each batch observed once all of it ran; a success ends the run at the end of its batch"
           : std::string("one point at a time")},
      {"check", levels > 0 ? "an instance is kept if its nominal trial fails and a point of a " + std::to_string(levels) +
                                 "-level grid over the bounds succeeds"
                           : std::string("an instance is kept if its nominal trial fails and one of the family's witness "
                                         "omegas (drawn from its geometry, by no optimiser) succeeds")},
      {"seeds",
       "every optimiser runs with seed + instance index on an instance (held_out: seed + 2^63 + instance index)"},
      {"instance_range",
       "tuning: instances drawn from the seed (used while choosing the default preset's rules); held_out: drawn from "
       "seed + 2^63, measured only at the end"},
      {"best_cost", "lowest objective (normalised j_T, failure cost for falls) among trials 0..k; a run that ended keeps its last value"}};
}

// 3. Statistics and files.
nlohmann::json write_summaries(const Sweep& sweep, const SampleEfficiencyOptions& options, int valid, const nlohmann::json& dropped,
                               std::map<std::string, std::vector<BenchmarkRun>>& runs) {
  const fs::path out(options.out_dir);
  std::vector<OptimizerStatistics> stats;
  nlohmann::json per_optimizer = nlohmann::json::object();
  for (const std::string& optimizer : options.optimizers) {
    stats.push_back(summarise_runs(optimizer, runs[optimizer], options.budget));
    per_optimizer[optimizer] = to_json(stats.back());
  }
  const SummaryTitle title{family_name(options.family) + (options.held_out ? " (held-out instances)" : ""), valid,
                           static_cast<int>(dropped.size()), options.budget};
  write_summary_csv(out / "summary.csv", stats);
  write_summary_markdown(out / "summary.md", title, stats);
  std::string figure_error;
  try {
    write_success_rate_figure(out, title, stats, options.gnuplot);
  } catch (const Error& e) {
    figure_error = e.what();  // the figures are a view of summary.json; their absence is not fatal
  }
  nlohmann::json summary;
  summary["family"] = family_name(options.family);
  summary["scenario_file"] = sweep.base.file;
  summary["seed"] = options.seed;
  summary["instance_range"] = options.held_out ? "held_out" : "tuning";
  summary["budget"] = options.budget;
  summary["full_budget"] = options.full_budget;
  summary["batch"] = options.batch;
  summary["jobs"] = options.jobs;
  summary["check_levels"] = sweep.levels;
  summary["failure_cost"] = sweep.base.termination.failure_cost;
  summary["bo_overrides"] = options.bo_overrides;
  summary["checks_reused_from"] = options.reuse_checks.empty() ? nlohmann::json(nullptr) : nlohmann::json(options.reuse_checks);
  summary["instances_generated"] = options.instances;
  summary["instances_valid"] = valid;
  summary["instances_dropped"] = dropped;
  summary["optimizers"] = options.optimizers;
  summary["results"] = per_optimizer;
  summary["rules"] = summary_rules(options, sweep.levels);
  summary["files"] = {{"instances", "instances.jsonl"}, {"runs", "runs.jsonl"},   {"csv", "summary.csv"},
                      {"markdown", "summary.md"},       {"figure", figure_error.empty() ? nlohmann::json("success_rate.png") : nlohmann::json(nullptr)}};
  if (!figure_error.empty()) summary["figure_error"] = figure_error;
  return summary;
}

// MPI when an MPI launcher started more than one rank (or WBTUNE_MPI=1); nullptr: this process
// alone, with the process pool.
std::unique_ptr<MpiWorld> start_mpi(const SampleEfficiencyOptions& options) {
  return parallel::join_mpi_job("the whole sweep",
                                "this machine's process pool (--jobs " + std::to_string(options.jobs) + ")", options.progress);
}

// Ranks > 0: compute what rank 0 sends, then end this process (rank 0 alone reports).
[[noreturn]] void serve_and_exit(std::unique_ptr<MpiWorld> world, const SampleEfficiencyOptions& options) {
  std::optional<Sweep> sweep;
  std::string setup_error;
  try {
    sweep = prepare_sweep(options);
  } catch (const std::exception& e) {
    setup_error = std::string("cannot set up the sweep: ") + e.what();  // every item this rank gets fails with this
  }
  world->serve([&](const std::string& item) {
    if (!sweep) throw Error(setup_error);
    return compute_item(*sweep, options, nlohmann::json::parse(item)).dump();
  });
  world.reset();  // MPI_Finalize
  std::exit(0);
}

}  // namespace

std::uint64_t instance_stream_seed(std::uint64_t seed, bool held_out) {
  return held_out ? seed + (std::uint64_t{1} << 63) : seed;
}

std::uint64_t run_seed(std::uint64_t seed, bool held_out, int instance) {
  return instance_stream_seed(seed, held_out) + static_cast<std::uint64_t>(instance);
}

nlohmann::json run_sample_efficiency(const SampleEfficiencyOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_options(options);
  std::unique_ptr<MpiWorld> world = start_mpi(options);
  if (world && world->rank() != 0) serve_and_exit(std::move(world), options);
  make_out_dir(options);
  const fs::path out(options.out_dir);
  const fs::path scratch = out / ".workers";
  const Sweep sweep = prepare_sweep(options);

  Spread spread;
  if (world) {
    if (options.progress)
      *options.progress << "MPI: " << world->size() << " ranks; each runs one item at a time"
                        << (options.jobs > 1 ? " (--jobs applies to a sweep without MPI)" : "") << std::endl;
    spread = [&](const std::string& name, const std::vector<nlohmann::json>& items, const JsonDone& on_done) {
      world->run_items(
          name, texts(items), [&](const std::string& item) { return compute_item(sweep, options, nlohmann::json::parse(item)).dump(); },
          json_done(on_done));
    };
  } else {
    spread = [&](const std::string& name, const std::vector<nlohmann::json>& items, const JsonDone& on_done) {
      run_in_processes(
          static_cast<int>(items.size()), options.jobs, scratch, name,
          [&](int k) { return compute_item(sweep, options, items[static_cast<std::size_t>(k)]).dump(); },
          in_item_order(json_done(on_done)));
    };
  }

  const std::vector<InstanceCheck> checks = run_checks(sweep, options, spread);
  std::vector<int> valid;
  nlohmann::json dropped = nlohmann::json::array();
  for (const InstanceCheck& c : checks) {
    if (c.valid)
      valid.push_back(c.instance);
    else
      dropped.push_back({{"instance", c.instance}, {"reason", c.reason}, {"parameters", sweep.instances[static_cast<std::size_t>(c.instance)].parameters}});
  }
  std::map<std::string, std::vector<BenchmarkRun>> runs = run_runs(sweep, options, valid, spread);
  std::error_code ec;
  fs::remove_all(scratch, ec);
  world.reset();  // the other ranks stop; MPI_Finalize

  nlohmann::json summary = write_summaries(sweep, options, static_cast<int>(valid.size()), dropped, runs);
  summary["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_json(out / "summary.json", summary);
  return summary;
}

}  // namespace wbtune::evaluation
