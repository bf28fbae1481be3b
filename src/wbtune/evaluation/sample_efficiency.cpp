#include "wbtune/evaluation/sample_efficiency.hpp"

#include "wbtune/bo/settings.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/instance_check.hpp"
#include "wbtune/evaluation/process_pool.hpp"
#include "wbtune/evaluation/run_statistics.hpp"
#include "wbtune/evaluation/summary_files.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace wbtune::evaluation {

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
  std::ifstream in(file, std::ios::binary);
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  char c = 0;
  while (in.get(c)) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  std::ostringstream text;
  text << std::hex << hash;
  return text.str();
}

std::string check_key(const std::string& scenario_file, const std::string& fingerprint, const nlohmann::json& parameters,
                      int levels) {
  return nlohmann::json{{"scenario_file", scenario_file}, {"fnv1a", fingerprint}, {"parameters", parameters}, {"levels", levels}}
      .dump();
}

}  // namespace

std::uint64_t instance_stream_seed(std::uint64_t seed, bool held_out) {
  return held_out ? seed + (std::uint64_t{1} << 63) : seed;
}

nlohmann::json run_sample_efficiency(const SampleEfficiencyOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_options(options);
  const fs::path out(options.out_dir);
  const fs::path scratch = out / ".workers";
  std::ostream* progress = options.progress;

  const std::string scenario_file = options.scenario_file.empty() ? default_family_scenario(options.family) : options.scenario_file;
  scenario::Scenario base = scenario::load_scenario(scenario_file);
  if (options.failure_cost) {
    if (!std::isfinite(*options.failure_cost) || !(*options.failure_cost > 0.0))
      throw Error("--failure-cost must be a finite value > 0, got " + std::to_string(*options.failure_cost));
    base.termination.failure_cost = *options.failure_cost;
  }
  if (!options.bo_overrides.is_null()) {
    if (!options.bo_overrides.is_object()) throw Error("--bo-overrides must be a JSON object, got " + options.bo_overrides.dump());
    if (base.optimisation.bo_overrides.is_null()) base.optimisation.bo_overrides = nlohmann::json::object();
    base.optimisation.bo_overrides.merge_patch(options.bo_overrides);
    try {
      (void)bo::settings_from_json(base.optimisation.bo_overrides, bo::default_settings());
    } catch (const Error& e) {
      throw Error(std::string("--bo-overrides: ") + e.what());
    }
  }
  const std::vector<ProblemInstance> instances = generate_instances(options.family, base, instance_stream_seed(options.seed, options.held_out), options.instances);
  const int levels = options.check_levels ? options.check_levels : check_levels(options.family);

  // 1. Checks: the nominal trial must fail, some grid point must succeed.
  std::vector<InstanceCheck> checks(instances.size());
  {
    const std::map<std::string, InstanceCheck> earlier = earlier_checks(options.reuse_checks);
    JsonLines log(out / "instances.jsonl");
    const std::string fingerprint = file_fingerprint(base.file);
    auto key_of = [&](int i) {
      return check_key(base.file, fingerprint, instances[static_cast<std::size_t>(i)].parameters, levels);
    };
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
    for (int i = 0; i < static_cast<int>(instances.size()); ++i) {
      const auto found = earlier.find(key_of(i));
      if (found != earlier.end())
        keep(i, found->second, ", reused");
      else
        to_run.push_back(i);
    }
    run_in_processes(
        static_cast<int>(to_run.size()), options.jobs, scratch, "check",
        [&](int k) { return to_json(check_instance(instances[static_cast<std::size_t>(to_run[static_cast<std::size_t>(k)])], levels)); },
        [&](int k, const nlohmann::json& result) {
          const int i = to_run[static_cast<std::size_t>(k)];
          InstanceCheck check;
          if (result.contains("error")) {
            check.reason = "dropped: the check could not run (" + result["error"].get<std::string>() + ")";
          } else {
            check = check_from_json(result);
          }
          keep(i, check, "");
        });
  }
  std::vector<int> valid;
  nlohmann::json dropped = nlohmann::json::array();
  for (const InstanceCheck& c : checks) {
    if (c.valid)
      valid.push_back(c.instance);
    else
      dropped.push_back({{"instance", c.instance}, {"reason", c.reason}, {"parameters", instances[static_cast<std::size_t>(c.instance)].parameters}});
  }

  // 2. Runs: every optimiser on every valid instance, the same seed for all on one instance.
  struct RunJob {
    int instance;
    std::string optimizer;
    std::uint64_t seed;
  };
  std::vector<RunJob> jobs;
  for (int instance : valid)
    for (const std::string& optimizer : options.optimizers)
      jobs.push_back({instance, optimizer, options.seed + static_cast<std::uint64_t>(instance)});
  std::map<std::string, std::vector<BenchmarkRun>> runs;
  {
    JsonLines log(out / "runs.jsonl");
    run_in_processes(
        static_cast<int>(jobs.size()), options.jobs, scratch, "run",
        [&](int j) {
          const RunJob& job = jobs[static_cast<std::size_t>(j)];
          return to_json(run_benchmark(instances[static_cast<std::size_t>(job.instance)], job.optimizer, options.budget,
                                       job.seed, options.full_budget));
        },
        [&](int j, const nlohmann::json& result) {
          const RunJob& job = jobs[static_cast<std::size_t>(j)];
          const BenchmarkRun run = result.contains("error") ? failed_run(job.instance, job.optimizer, job.seed, options.budget, result)
                                                            : run_from_json(result);
          log.append(to_json(run));
          runs[job.optimizer].push_back(run);
          if (progress) {
            *progress << "run " << std::setw(10) << std::left << job.optimizer << std::right << " instance " << job.instance << ": ";
            if (!run.error.empty())
              *progress << "ERROR " << run.error;
            else if (run.trials_to_success)
              *progress << "success at trial " << *run.trials_to_success;
            else
              *progress << "no success in " << run.trials.size() - 1 << " trials (" << run.end_reason << ")";
            *progress << " (" << std::fixed << std::setprecision(1) << run.wall_s << " s)" << std::endl;
          }
        });
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);

  // 3. Statistics and files.
  std::vector<OptimizerStatistics> stats;
  nlohmann::json per_optimizer = nlohmann::json::object();
  for (const std::string& optimizer : options.optimizers) {
    stats.push_back(summarise_runs(optimizer, runs[optimizer], options.budget));
    per_optimizer[optimizer] = to_json(stats.back());
  }
  const SummaryTitle title{family_name(options.family) + (options.held_out ? " (held-out instances)" : ""), static_cast<int>(valid.size()), static_cast<int>(dropped.size()),
                           options.budget};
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
  summary["scenario_file"] = base.file;
  summary["seed"] = options.seed;
  summary["instance_range"] = options.held_out ? "held_out" : "tuning";
  summary["budget"] = options.budget;
  summary["full_budget"] = options.full_budget;
  summary["jobs"] = options.jobs;
  summary["check_levels"] = levels;
  summary["failure_cost"] = base.termination.failure_cost;
  summary["bo_overrides"] = options.bo_overrides;
  summary["checks_reused_from"] = options.reuse_checks.empty() ? nlohmann::json(nullptr) : nlohmann::json(options.reuse_checks);
  summary["instances_generated"] = options.instances;
  summary["instances_valid"] = static_cast<int>(valid.size());
  summary["instances_dropped"] = dropped;
  summary["optimizers"] = options.optimizers;
  summary["results"] = per_optimizer;
  summary["rules"] = {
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
      {"check", "an instance is kept if its nominal trial fails and a point of a " + std::to_string(levels) +
                    "-level grid over the bounds succeeds"},
      {"seeds", "every optimiser runs with seed + instance index on an instance"},
      {"instance_range",
       "tuning: instances drawn from the seed (used while choosing the default preset's rules); held_out: drawn from "
       "seed + 2^63, measured only at the end"},
      {"best_cost", "lowest objective (normalised j_T, failure cost for falls) among trials 0..k; a run that ended keeps its last value"}};
  summary["files"] = {{"instances", "instances.jsonl"}, {"runs", "runs.jsonl"},   {"csv", "summary.csv"},
                      {"markdown", "summary.md"},       {"figure", figure_error.empty() ? nlohmann::json("success_rate.png") : nlohmann::json(nullptr)}};
  if (!figure_error.empty()) summary["figure_error"] = figure_error;
  summary["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_json(out / "summary.json", summary);
  return summary;
}

}  // namespace wbtune::evaluation
