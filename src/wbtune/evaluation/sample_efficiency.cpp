#include "wbtune/evaluation/sample_efficiency.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/wall_clock.hpp"
#include "wbtune/evaluation/benchmark_run.hpp"
#include "wbtune/evaluation/box_reflection.hpp"
#include "wbtune/evaluation/check_cache.hpp"
#include "wbtune/evaluation/experience_runs.hpp"
#include "wbtune/evaluation/instance_check.hpp"
#include "wbtune/evaluation/sweep_setup.hpp"
#include "wbtune/evaluation/sweep_summary.hpp"
#include "wbtune/evaluation/sweep_workers.hpp"
#include "wbtune/evaluation/work_items.hpp"
#include "wbtune/io/line_log.hpp"
#include "wbtune/record/benchmark_summary.hpp"

#include <filesystem>
#include <iomanip>
#include <map>
#include <memory>
#include <ostream>

namespace wbtune::evaluation {

namespace fs = std::filesystem;

namespace {

// 1. Checks: the nominal trial must fail, some grid point must succeed. Returns one per instance.
std::vector<InstanceCheck> run_checks(const Sweep& sweep, const SampleEfficiencyOptions& options, const Spread& spread) {
  const std::vector<ProblemInstance>& instances = sweep.instances;
  std::vector<InstanceCheck> checks(instances.size());
  const std::map<std::string, InstanceCheck> earlier = earlier_checks(options.reuse_checks);
  io::LineLog log((fs::path(options.out_dir) / "instances.jsonl").string());
  const std::string fingerprint = file_fingerprint(sweep.base.file);
  auto key_of = [&](int i) { return check_key(sweep.base.file, fingerprint, instances[static_cast<std::size_t>(i)].parameters, sweep.levels); };
  auto keep = [&](int i, InstanceCheck check, const std::string& how) {
    check.instance = i;
    checks[static_cast<std::size_t>(i)] = check;
    const InstanceParameters& parameters = instances[static_cast<std::size_t>(i)].parameters;
    log.append(record::to_text(record::InstanceLine{check, parameters, key_of(i)}));
    if (options.progress)
      *options.progress << "check instance " << i << " " << parameters_text(parameters) << ": " << check.reason << " ("
                        << std::fixed << std::setprecision(1) << check.wall_s << " s" << how << ")" << std::endl;
  };
  std::vector<int> to_run;
  std::vector<std::string> items;
  for (int i = 0; i < static_cast<int>(instances.size()); ++i) {
    const auto found = earlier.find(record::to_text(key_of(i)));
    if (found != earlier.end()) {
      keep(i, found->second, ", reused");
    } else {
      to_run.push_back(i);
      items.push_back(record::to_text(check_item(sweep, i)));
    }
  }
  spread("check", items, [&](int k, const parallel::JobResult& result) { keep(to_run[static_cast<std::size_t>(k)], check_result(result), ""); });
  return checks;
}

void print_run(std::ostream& progress, const BenchmarkRun& run) {
  progress << "run " << std::setw(10) << std::left << run.optimizer << std::right << " instance " << run.instance;
  if (run.repeat) progress << " repeat " << *run.repeat;
  progress << ": ";
  if (!run.error.empty())
    progress << "ERROR " << run.error;
  else if (run.trials_to_success)
    progress << "success at trial " << *run.trials_to_success;
  else
    progress << "no success in " << run.trials.size() - 1 << " trials (" << run.end_reason << ")";
  progress << " (" << std::fixed << std::setprecision(1) << run.wall_s << " s)" << std::endl;
}

// 2. Runs: every optimiser on every valid instance, `repeats` times, the same seed for all on one
// run (instance, repeat); in run order: instance, repeat, optimiser.
std::map<std::string, std::vector<BenchmarkRun>> run_runs(const Sweep& sweep, const SampleEfficiencyOptions& options,
                                                          const std::vector<int>& valid, const Spread& spread) {
  std::vector<SweepItem> items;
  std::vector<std::string> texts;
  for (int instance : valid)
    for (int repeat = 0; repeat < options.repeats; ++repeat)
      for (const std::string& optimizer : swept_optimizers(options.optimizers, options.warm_from)) {
        items.push_back(run_item(sweep, instance, optimizer, run_seed(options.seed, options.held_out, instance, repeat)));
        if (options.repeats > 1) items.back().repeat = repeat;  // one run per instance: the lines as they always were
        texts.push_back(record::to_text(items.back()));
      }
  std::map<std::string, std::vector<BenchmarkRun>> runs;
  io::LineLog log((fs::path(options.out_dir) / "runs.jsonl").string());
  spread("run", texts, [&](int j, const parallel::JobResult& result) {
    const SweepItem& item = items[static_cast<std::size_t>(j)];
    const BenchmarkRun run = run_result(item, options.budget, result);
    log.append(record::to_text(run));
    runs[item.optimizer].push_back(run);
    if (options.progress) print_run(*options.progress, run);
  });
  return runs;
}

// The instances the check dropped, with why, in instance order.
std::vector<record::DroppedInstance> dropped_instances(const Sweep& sweep, const std::vector<InstanceCheck>& checks) {
  std::vector<record::DroppedInstance> dropped;
  for (const InstanceCheck& c : checks)
    if (!c.valid) dropped.push_back({c.instance, c.reason, sweep.instances[static_cast<std::size_t>(c.instance)].parameters});
  return dropped;
}

}  // namespace

std::uint64_t instance_stream_seed(std::uint64_t seed, bool held_out) {
  return held_out ? seed + (std::uint64_t{1} << 63) : seed;
}

std::uint64_t run_seed(std::uint64_t seed, bool held_out, int instance, int repeat) {
  const std::uint64_t stream = instance_stream_seed(seed, held_out);
  if (repeat == 0) return stream + static_cast<std::uint64_t>(instance);
  const std::uint64_t hash = mix64(mix64(mix64(stream) + static_cast<std::uint64_t>(instance)) + static_cast<std::uint64_t>(repeat));
  constexpr std::uint64_t top = std::uint64_t{1} << 63;
  return held_out ? hash | top : hash & ~top;  // the range in the top bit, as the instance streams
}

record::BenchmarkSummary run_sample_efficiency(const SampleEfficiencyOptions& options) {
  const WallClock::time_point wall_start = WallClock::now();
  check_options(options);
  std::unique_ptr<parallel::MpiWorld> world = start_mpi(options);
  if (world && world->rank() != 0) serve_and_exit(std::move(world), options);
  make_out_dir(options);
  const fs::path out(options.out_dir);
  const fs::path scratch = out / ".workers";
  const Sweep sweep = prepare_sweep(options);
  const Spread spread = make_spread(world.get(), sweep, options, scratch);

  const std::vector<InstanceCheck> checks = run_checks(sweep, options, spread);
  std::vector<int> valid;
  for (const InstanceCheck& c : checks)
    if (c.valid) valid.push_back(c.instance);
  const std::map<std::string, std::vector<BenchmarkRun>> runs = run_runs(sweep, options, valid, spread);
  std::error_code ec;
  fs::remove_all(scratch, ec);
  world.reset();  // the other ranks stop; MPI_Finalize

  SampleEfficiencyOptions swept = options;  // the warm variants are rows of their own
  swept.optimizers = swept_optimizers(options.optimizers, options.warm_from);
  record::BenchmarkSummary summary = write_summaries(sweep, swept, static_cast<int>(valid.size()), dropped_instances(sweep, checks), runs);
  summary.wall_s = seconds_since(wall_start);
  record::write_benchmark_summary(out / "summary.json", summary);
  return summary;
}

}  // namespace wbtune::evaluation
