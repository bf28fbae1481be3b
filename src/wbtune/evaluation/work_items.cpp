#include "wbtune/evaluation/work_items.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/experience_runs.hpp"

#include <optional>

namespace wbtune::evaluation {

namespace {

// Where a work item or result came from, for the readers' messages.
constexpr const char* kItem = "sweep work item";
constexpr const char* kResult = "sweep work result";

// The process that runs an item must have drawn the same instance as the one that sent it.
const ProblemInstance& instance_of(const Sweep& sweep, const SweepItem& item) {
  const int i = item.instance;
  if (i < 0 || i >= static_cast<int>(sweep.instances.size()))
    throw Error("work item for instance " + std::to_string(i) + ", but this process generated " +
                std::to_string(sweep.instances.size()) + " instances");
  const ProblemInstance& instance = sweep.instances[static_cast<std::size_t>(i)];
  if (item.parameters != instance.parameters)
    throw Error("instance " + std::to_string(i) + " differs from the one rank 0 generated (" + parameters_text(instance.parameters) +
                " here, " + parameters_text(item.parameters) + " there): is the scenario file the same on every host?");
  return instance;
}

// The record a job sent back, or why there is none: the job's own error, or what the reader
// refused in its text.
template <class Record, class Reader>
std::optional<Record> read_result(const parallel::JobResult& result, Reader read, std::string& error) {
  error = result.error;
  if (!error.empty()) return std::nullopt;
  try {
    return read(result.value, kResult);
  } catch (const Error& e) {
    error = e.what();
    return std::nullopt;
  }
}

}  // namespace

SweepItem check_item(const Sweep& sweep, int i) {
  SweepItem item;
  item.kind = SweepItem::Kind::check;
  item.instance = i;
  item.parameters = sweep.instances[static_cast<std::size_t>(i)].parameters;
  return item;
}

SweepItem run_item(const Sweep& sweep, int i, const std::string& optimizer, std::uint64_t seed) {
  SweepItem item = check_item(sweep, i);
  item.kind = SweepItem::Kind::run;
  item.optimizer = optimizer;
  item.seed = seed;
  return item;
}

std::string compute_item(const Sweep& sweep, const SampleEfficiencyOptions& options, const std::string& text) {
  const SweepItem item = record::sweep_item_from_text(text, kItem);
  const ProblemInstance& instance = instance_of(sweep, item);
  if (item.kind == SweepItem::Kind::check) return record::to_text(check_instance(instance, sweep.levels));
  const bool warm = is_warm_variant(item.optimizer);
  BenchmarkRun run = run_benchmark(instance, cold_optimizer(item.optimizer), options.budget, item.seed, options.full_budget,
                                   options.batch, options.reflect, warm ? warm_start_from(options.warm_from) : OptimizerWrap{});
  run.optimizer = item.optimizer;
  run.repeat = item.repeat;
  // Before the text, which keeps of each trial what the summaries need only.
  if (!options.learn_into.empty()) learn_run(options.learn_into, instance, run);
  return record::to_text(run);
}

InstanceCheck check_result(const parallel::JobResult& result) {
  std::string error;
  if (auto check = read_result<InstanceCheck>(result, record::instance_check_from_text, error)) return *check;
  InstanceCheck check;
  check.reason = "dropped: the check could not run (" + error + ")";
  return check;
}

BenchmarkRun run_result(const SweepItem& item, int budget, const parallel::JobResult& result) {
  std::string error;
  if (auto run = read_result<BenchmarkRun>(result, record::benchmark_run_from_text, error)) return *run;
  // The job a child process runs may throw anything; the result still says which run it was.
  BenchmarkRun run;
  run.instance = item.instance;
  run.optimizer = item.optimizer;
  run.seed = item.seed;
  run.repeat = item.repeat;
  run.budget = budget;
  run.end_reason = "error";
  run.error = error;
  return run;
}

}  // namespace wbtune::evaluation
