// `wbtune bench execution`: what running trials outside wbtune costs and whether it changes
// anything. Each scenario is optimised in process, and with the same budget and seed through
//   - the command route, this executable's own `play-trial` as the trial program (a process
//     per trial that loads the scenario, runs wbtune's rollout of the reference, writes its log);
//   - the HTTP route: a `serve` StudyServer on a free loopback port and a robot loop in this
//     process (ask, wbtune's rollout of the reference into an executed log, tell).
// The optimiser's work and the rollouts are the same in all three, so the difference of the wall
// times (until the last trial is logged) is the route's cost: writing the reference, starting the
// program (command: it loads the scenario and the model), moving the reference and the log,
// reading, checking and scoring the log.
// Figures per scenario (key suffix: fixed / floating for the two shipped ones): trials,
// in_process_trial_s (the rollout, median), command_trial_s, command_overhead_per_trial_s,
// command_overhead_ratio (overhead / rollout), http_overhead_per_trial_s, http_overhead_ratio,
// max_omega_diff and max_cost_diff between the in-process trials and each route's (the largest
// of the two routes; 0 when both reproduce the run exactly).
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/execution/command_executor.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/serve/study_server.hpp"

#include <httplib.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <fstream>
#include <iostream>
#include <sstream>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Run {
  double wall_s = 0.0;
  std::vector<wbtune::record::TrialRecord> trials;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The wall time until the last trial was logged.
Run optimise(const wbtune::scenario::TrialRunner& runner, const fs::path& dir, int max_trials,
             const wbtune::execution::TrialExecutor* executor) {
  wbtune::optim::TaskOptimizationOptions options;
  options.out_dir = dir.string();
  options.overwrite = true;
  options.max_trials = max_trials;
  options.executor = executor;
  Run run;
  const auto start = Clock::now();
  options.on_trial = [&](const wbtune::record::TrialRecord&) { run.wall_s = seconds_since(start); };
  wbtune::optim::optimize_task(runner, options);
  run.trials = wbtune::record::read_trial_log(dir / "trials.jsonl").records;
  return run;
}

// A study served over HTTP on a free loopback port, its robot loop here: ask, wbtune's own
// rollout of the reference, tell. The wall time until the last log was accepted.
Run serve_and_play(const std::string& scenario_file, const wbtune::scenario::TrialRunner& runner, const fs::path& root, int max_trials) {
  using Json = nlohmann::json;
  wbtune::serve::ServeSettings settings;
  settings.root = root.string();
  settings.port = 0;
  wbtune::serve::StudyServer server(settings);
  const int port = server.bind();
  std::thread listening([&server] { server.listen(); });
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(600, 0);
  Run run;
  const auto start = Clock::now();
  const auto post = [&](const std::string& path, const std::string& body, const char* type) {
    const auto r = client.Post(path.c_str(), body, type);
    if (!r) throw wbtune::Error("bench execution: no answer from the server to " + path);
    return Json::parse(r->body);
  };
  post("/studies", Json{{"name", "bench"}, {"scenario", fs::absolute(scenario_file).string()}, {"max_trials", max_trials}}.dump(),
       "application/json");
  const std::string log_file = (root / "robot-log.csv").string();
  for (;;) {
    const Json asked = post("/studies/bench/ask?wait=60", "", "application/json");
    if (asked.contains("done")) break;
    if (!asked.contains("trial_id")) continue;
    const std::vector<double> values = asked["reference"]["omega"]["values"].get<std::vector<double>>();
    wbtune::scenario::TrialLogFiles logs;
    logs.executed_csv = log_file;
    runner.run(Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())), logs);
    std::ifstream in(log_file);
    std::ostringstream text;
    text << in.rdbuf();
    const Json verdict = post(asked["tell"].get<std::string>(), text.str(), "text/csv");
    if (!verdict.value("accepted", false)) throw wbtune::Error("bench execution: a log was refused: " + verdict.dump());
    run.wall_s = seconds_since(start);
  }
  server.stop();
  listening.join();
  run.trials = wbtune::record::read_trial_log(root / "bench" / "trials.jsonl").records;
  return run;
}

// The largest differences of omega and cost between two runs' trials (infinite when they differ in number).
std::pair<double, double> differences(const Run& a, const Run& b) {
  if (a.trials.size() != b.trials.size()) return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double omega = 0.0, cost = 0.0;
  for (std::size_t i = 0; i < a.trials.size(); ++i) {
    for (std::size_t k = 0; k < a.trials[i].omega.size(); ++k) omega = std::max(omega, std::abs(a.trials[i].omega[k] - b.trials[i].omega[k]));
    cost = std::max(cost, std::abs(a.trials[i].cost.objective - b.trials[i].cost.objective));
  }
  return {omega, cost};
}

std::string this_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw wbtune::Error("bench execution: cannot find this executable (/proc/self/exe): " + ec.message());
  return self.string();
}

void run(const std::vector<std::string>& scenarios, int max_trials, bool json) {
  const wbtune::execution::CommandExecutor play({"'" + this_executable() + "' play-trial {reference} > /dev/null", 600, 1});
  const wbtune::io::ScratchFolder scratch("wbtune-bench-execution-");
  std::vector<std::string> names;
  std::vector<bool> floating;
  std::vector<std::unique_ptr<wbtune::scenario::TrialRunner>> runners;
  for (const std::string& file : scenarios) {
    runners.push_back(std::make_unique<wbtune::scenario::TrialRunner>(wbtune::scenario::load_scenario(file)));
    names.push_back(fs::path(file).stem().string());
    floating.push_back(runners.back()->robot().floating_base());
  }
  const std::vector<std::string> suffixes = wbtune::cli::bench_suffixes(names, floating);
  wbtune::record::BenchFigures figures;
  for (std::size_t s = 0; s < runners.size(); ++s) {
    const Run in_process = optimise(*runners[s], scratch.path() / (names[s] + "-in-process"), max_trials, nullptr);
    const Run command = optimise(*runners[s], scratch.path() / (names[s] + "-command"), max_trials, &play);
    const Run http = serve_and_play(scenarios[s], *runners[s], scratch.path() / (names[s] + "-serve"), max_trials);
    std::vector<double> rollout;
    for (const auto& t : in_process.trials) rollout.push_back(t.rollout_wall_s);
    const auto [command_omega, command_cost] = differences(in_process, command);
    const auto [http_omega, http_cost] = differences(in_process, http);
    const double trials = static_cast<double>(in_process.trials.size());
    const double rollout_s = wbtune::cli::quantile(rollout, 0.5);
    const double command_overhead = (command.wall_s - in_process.wall_s) / trials;
    const double http_overhead = (http.wall_s - in_process.wall_s) / trials;
    std::cout << std::fixed << std::setprecision(3) << names[s] << ": " << in_process.trials.size() << " trials; in process "
              << in_process.wall_s << " s (rollout " << rollout_s << " s a trial); command route " << command.wall_s << " s, "
              << command_overhead << " s a trial more (" << 100.0 * command_overhead / rollout_s << " % of a rollout); HTTP route "
              << http.wall_s << " s, " << http_overhead << " s a trial more (" << 100.0 * http_overhead / rollout_s
              << " %); largest differences " << std::scientific << std::max(command_omega, http_omega) << " in omega, "
              << std::max(command_cost, http_cost) << " in cost" << std::endl;
    const std::string& k = suffixes[s];
    figures.set("trials_" + k, static_cast<int>(trials));
    figures.set("in_process_trial_s_" + k, rollout_s);
    figures.set("command_trial_s_" + k, command.wall_s / trials);
    figures.set("command_overhead_per_trial_s_" + k, command_overhead);
    figures.set("command_overhead_ratio_" + k, command_overhead / rollout_s);
    figures.set("http_overhead_per_trial_s_" + k, http_overhead);
    figures.set("http_overhead_ratio_" + k, http_overhead / rollout_s);
    figures.set("max_omega_diff_" + k, std::max(command_omega, http_omega));
    figures.set("max_cost_diff_" + k, std::max(command_cost, http_cost));
  }
  wbtune::cli::print_bench_result(figures, json);
}

const wbtune::cli::RegisterCommand registration{
    {"bench", "execution",
     "the command route (a trial program per trial) against in-process trials: overhead per trial and differences",
     [](CLI::App& app) {
       static bool json = false;
       static int max_trials = 5;
       static std::vector<std::string> scenarios;
       app.add_flag("--json", json, "print the figures as one JSON object on the last line");
       app.add_option("--max-trials", max_trials, "optimisation trials after the nominal one (default 5)")
           ->check(wbtune::cli::whole_number(1, 1000));
       app.add_option("--scenario", scenarios, "scenario files (default: the obstacle and heavy-weight scenarios)");
       app.callback([] { run(scenarios.empty() ? wbtune::cli::shipped_bench_scenarios() : scenarios, max_trials, json); });
     }}};

}  // namespace
