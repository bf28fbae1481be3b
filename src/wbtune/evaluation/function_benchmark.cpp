#include "wbtune/evaluation/function_benchmark.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/run_statistics.hpp"
#include "wbtune/evaluation/seed_mix.hpp"
#include "wbtune/evaluation/test_function_suite.hpp"
#include "wbtune/io/file_hash.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>

namespace wbtune::evaluation {

namespace {

constexpr int kResamples = 2000;

// Every optimiser gets the same seed on the same (function, dimension, instance, seed index).
std::uint64_t run_seed(std::uint64_t suite_seed, const FunctionRun& r) {
  return mix64(suite_seed ^ mix64(io::fnv1a(r.function) ^ mix64((static_cast<std::uint64_t>(r.dimension) << 40) ^
                                                          (static_cast<std::uint64_t>(r.instance) << 20) ^
                                                          static_cast<std::uint64_t>(r.seed_index))));
}

optimizers::OptimizerIdentity identity_of(const std::string& optimizer, const std::string& bo_overrides) {
  optimizers::OptimizerChoice choice{optimizer, std::nullopt, "{}"};
  if (!bo_overrides.empty() && optimizers::identify_optimizer(choice).kind == "bo")
    choice = optimizers::with_settings_patch(choice, "bo", bo_overrides);
  return optimizers::identify_optimizer(choice);
}

// One run: the centre first, then budget - 1 suggestions; the regret at the lowest observation.
double regret_of_run(const TestFunction& f, const optimizers::OptimizerIdentity& identity, std::uint64_t seed) {
  optimizers::OptimizerRequest request;
  request.identity = identity;
  request.lower = f.lower();
  request.upper = f.upper();
  // A test function has no resolution: a grid step would also be the BO's repeat guard
  // (half a step on every axis is "the same trial"), which stalled the default preset at a
  // regret of 0.08 on the 2-D sphere. Only the paper preset, which searches a grid, gets one.
  if (identity.kind == "bo" && identity.preset == "paper") request.grid_steps = (request.upper - request.lower) / 10.0;
  request.default_point = Eigen::VectorXd::Zero(f.dimension);
  request.seed = seed;
  request.may_stop = false;
  const std::unique_ptr<optimizers::Optimizer> optimizer = optimizers::make_optimizer(request);
  bo::Random noise(mix64(seed ^ 0x6e6f697365ull));
  Eigen::VectorXd best_x = request.default_point;
  double best_y = f.observe(best_x, noise);
  optimizer->observe(best_x, best_y);
  for (int i = 1; i < function_benchmark_budget(f.dimension); ++i) {
    const Eigen::VectorXd x = optimizer->suggest();
    const double y = f.observe(x, noise);
    optimizer->observe(x, y);
    if (y < best_y) std::tie(best_x, best_y) = std::tie(x, y);
  }
  return f.value(best_x);
}

void check_options(const FunctionBenchmarkOptions& o) {
  if (o.instances < 1) throw Error("function benchmark: " + std::to_string(o.instances) + " instances, expected at least 1");
  if (o.seeds < 1) throw Error("function benchmark: " + std::to_string(o.seeds) + " seeds, expected at least 1");
  if (o.jobs < 1) throw Error("function benchmark: " + std::to_string(o.jobs) + " jobs, expected at least 1");
  if (std::find(o.optimizers.begin(), o.optimizers.end(), "random") == o.optimizers.end())
    throw Error("function benchmark: the optimisers must include random (the reference of the normalised score)");
  for (const std::string& f : o.functions) make_test_function(f, 2, 0, o.seed);  // names the unknown one
  for (int d : o.dimensions)
    if (d < 2) throw Error("function benchmark: dimension " + std::to_string(d) + " is below 2");
  for (const std::string& name : o.optimizers) identity_of(name, o.bo_overrides);
}

std::vector<FunctionRun> planned_runs(const FunctionBenchmarkOptions& o) {
  const std::vector<std::string> functions = o.functions.empty() ? test_function_kinds() : o.functions;
  std::vector<FunctionRun> runs;
  for (const std::string& f : functions)
    for (int d : o.dimensions)
      for (int i = 0; i < o.instances; ++i)
        for (int s = 0; s < o.seeds; ++s)
          for (const std::string& opt : o.optimizers) runs.push_back({f, d, i, s, opt, 0.0, 0.0});
  return runs;
}

// The runs on `jobs` threads; the first error is rethrown once every thread has ended.
void carry_out(std::vector<FunctionRun>& runs, const FunctionBenchmarkOptions& o) {
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::exception_ptr error;
  std::mutex mutex;  // guards error, done and the progress stream
  const std::size_t step = std::max<std::size_t>(1, runs.size() / 20);
  const auto work = [&] {
    for (std::size_t k = next++; k < runs.size(); k = next++) {
      try {
        FunctionRun& r = runs[k];
        const TestFunction f = make_test_function(r.function, r.dimension, r.instance, o.seed);
        r.regret = regret_of_run(f, identity_of(r.optimizer, o.bo_overrides), run_seed(o.seed, r));
        const std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (o.progress && (done % step == 0 || done == runs.size()))
          *o.progress << "bo-suite: " << done << " of " << runs.size() << " runs done" << std::endl;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = runs.size();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < o.jobs; ++j) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

using InstanceKey = std::tuple<std::string, int, int>;  // function, dimension, instance

double normalised_score(double regret, double random_median) {
  if (random_median > 0.0) return 100.0 * (1.0 - regret / random_median);
  return regret > 0.0 ? -100.0 : 0.0;  // random search found the optimum: nothing to gain, only to lose
}

void score_runs(std::vector<FunctionRun>& runs) {
  std::map<InstanceKey, std::vector<double>> random_regrets;
  for (const FunctionRun& r : runs)
    if (r.optimizer == "random") random_regrets[{r.function, r.dimension, r.instance}].push_back(r.regret);
  std::map<InstanceKey, double> random_median;
  for (const auto& [key, regrets] : random_regrets) random_median[key] = censored_quantile(regrets, 0.5);
  for (FunctionRun& r : runs) r.score = normalised_score(r.regret, random_median.at({r.function, r.dimension, r.instance}));
}

FunctionCell cell_of(const std::vector<const FunctionRun*>& runs, std::uint64_t seed) {
  const FunctionRun& first = *runs.front();
  FunctionCell c;
  c.function = first.function;
  c.dimension = first.dimension;
  c.optimizer = first.optimizer;
  std::vector<double> regrets;
  double score = 0.0;
  for (const FunctionRun* r : runs) {
    regrets.push_back(r->regret);
    score += r->score;
  }
  c.runs = static_cast<int>(regrets.size());
  c.median_regret = censored_quantile(regrets, 0.5);
  c.q25_regret = censored_quantile(regrets, 0.25);
  c.q75_regret = censored_quantile(regrets, 0.75);
  c.worst_regret = *std::max_element(regrets.begin(), regrets.end());
  c.median_regret_interval =
      bootstrap_median_interval(regrets, kResamples, bootstrap_seed(seed, c.function + "/" + std::to_string(c.dimension) + "/" + c.optimizer));
  c.score = score / c.runs;
  return c;
}

}  // namespace

int function_benchmark_budget(int dimension) { return dimension < 10 ? 50 : 100; }

FunctionBenchmarkResult run_function_benchmark(const FunctionBenchmarkOptions& options) {
  check_options(options);
  FunctionBenchmarkResult result;
  result.runs = planned_runs(options);
  carry_out(result.runs, options);
  score_runs(result.runs);
  std::map<std::tuple<std::string, int, std::string>, std::vector<const FunctionRun*>> groups;
  std::vector<std::tuple<std::string, int, std::string>> order;
  for (const FunctionRun& r : result.runs) {
    auto& group = groups[{r.function, r.dimension, r.optimizer}];
    if (group.empty()) order.emplace_back(r.function, r.dimension, r.optimizer);
    group.push_back(&r);
  }
  for (const auto& key : order) result.cells.push_back(cell_of(groups.at(key), options.seed));
  for (const std::string& opt : options.optimizers) {
    double sum = 0.0;
    int n = 0;
    for (const FunctionCell& c : result.cells)
      if (c.optimizer == opt) sum += c.score, ++n;
    result.overall_scores.emplace_back(opt, n ? sum / n : 0.0);
  }
  return result;
}

namespace {

std::string g3(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

const FunctionCell* find_cell(const FunctionBenchmarkResult& r, const std::string& f, int d, const std::string& opt) {
  for (const FunctionCell& c : r.cells)
    if (c.function == f && c.dimension == d && c.optimizer == opt) return &c;
  return nullptr;
}

}  // namespace

std::string function_benchmark_markdown(const FunctionBenchmarkResult& result, const std::vector<std::string>& optimizers) {
  if (optimizers.empty()) throw Error("function benchmark: no optimisers to table");
  std::vector<std::string> needed = optimizers;
  needed.push_back("random");  // the reference of the last two columns
  for (const FunctionCell& c : result.cells)
    for (const std::string& o : needed)
      if (!find_cell(result, c.function, c.dimension, o))
        throw Error("function benchmark: optimiser '" + o + "' has no runs on " + c.function + " in " +
                    std::to_string(c.dimension) + " dimensions");
  const std::string& first = optimizers.front();
  std::ostringstream out;
  out << "Median regret [95 % bootstrap interval] (normalised score) per function and dimension, over instances x seeds; "
      << "the last two columns hold `" << first << "` against random search: its median below random search's lower "
      << "quartile, and its worst run no worse than random search's median.\n\n| function | d |";
  for (const std::string& o : optimizers) out << " `" << o << "` |";
  out << " median < random q25 | worst <= random median |\n| --- | ---: |";
  for (std::size_t i = 0; i < optimizers.size() + 2; ++i) out << " ---: |";
  out << "\n";
  for (const FunctionCell& c : result.cells) {
    if (c.optimizer != optimizers.front()) continue;
    out << "| " << c.function << " | " << c.dimension << " |";
    for (const std::string& o : optimizers) {
      const FunctionCell* x = find_cell(result, c.function, c.dimension, o);
      out << " " << g3(x->median_regret) << " [" << g3(x->median_regret_interval.low) << ", "
          << g3(x->median_regret_interval.high) << "] (" << g3(x->score) << ") |";
    }
    const FunctionCell* random = find_cell(result, c.function, c.dimension, "random");
    out << " " << (c.median_regret < random->q25_regret ? "yes" : "**no**") << " | "
        << (c.worst_regret <= random->median_regret ? "yes" : "**no**") << " |\n";
  }
  out << "\nOverall normalised score (mean over functions and dimensions; 100: the optimum, 0: random search):";
  for (const auto& [name, score] : result.overall_scores) out << " `" << name << "` " << g3(score) << ";";
  out << "\n";
  return out.str();
}

std::string function_benchmark_runs_csv(const FunctionBenchmarkResult& result) {
  std::ostringstream out;
  out << "function,dimension,instance,seed,optimizer,regret,score\n";
  char regret[32], score[32];
  for (const FunctionRun& r : result.runs) {
    std::snprintf(regret, sizeof regret, "%.10g", r.regret);
    std::snprintf(score, sizeof score, "%.6g", r.score);
    out << r.function << ',' << r.dimension << ',' << r.instance << ',' << r.seed_index << ',' << r.optimizer << ',' << regret
        << ',' << score << '\n';
  }
  return out.str();
}

}  // namespace wbtune::evaluation
