// `wbtune bench control`: cost of one whole-body control step (model update + QP assembly +
// solve + torques) and of the physics, measured over the nominal trial of real scenarios
// (--scenario, repeatable; default: the paper's obstacle avoidance, fixed base, and heavy
// weight, floating base), whatever robot their descriptions name. Also prints the tracking
// error of the optimised task and the rollout's real-time factor, so that robots, meshes and
// control periods can be compared.
#include "wbtune/cli/bench_output.hpp"
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace wbtune;

struct RunFigures {
  std::string name, formulation;  // formulation: the controller's treatment of each sole contact
  bool floating = false;
  std::vector<double> control_us, cpu_us, model_us, build_us, qp_us, iterations, physics_us;
  int direct_warm_starts = 0;  // steps whose QP reused the previous active set directly
  int fallbacks = 0;
  double task_rms = 0.0, sim_time = 0.0, wall_time = 0.0;
  std::string status;
};

void collect(RunFigures& f, const simulation::StepReport& r, const control::ControlOutput& c) {
  f.control_us.push_back(c.timings.total);
  f.cpu_us.push_back(c.timings.cpu_total);
  f.qp_us.push_back(c.timings.qp);
  f.model_us.push_back(c.timings.model);
  f.build_us.push_back(c.timings.build);
  f.iterations.push_back(c.qp_iterations);
  if (c.qp_direct_warm_start) ++f.direct_warm_starts;
  if (r.physics_steps > 0) f.physics_us.push_back(r.physics_us / r.physics_steps);
  if (c.mode != control::ControlMode::Optimal) ++f.fallbacks;
}

// The nominal trial of one scenario, every control step observed.
RunFigures run_scenario(const std::string& file, double period) {
  scenario::Scenario s = scenario::load_scenario(file);
  if (period > 0.0) s.control_period = period;
  const scenario::TrialRunner runner(s);
  RunFigures f;
  f.name = s.name;
  f.floating = runner.robot().floating_base();
  f.formulation = runner.formulation_summary();
  const std::string& task = s.optimisation.task;
  double squared = 0.0;
  const scenario::TrialOutcome outcome =
      runner.run(runner.default_omega(), {}, [&](const simulation::StepReport& r, const control::ControlOutput& c) {
        collect(f, r, c);
        for (const auto& t : c.tasks)
          if (t.name == task) squared += t.error.squaredNorm();
      });
  if (f.control_us.empty()) throw Error("bench control: " + file + ": the trial ended before its first control step");
  f.task_rms = std::sqrt(squared / static_cast<double>(f.control_us.size()));
  f.sim_time = outcome.sim_time;
  f.wall_time = outcome.wall_time;
  f.status = outcome.failure.empty() ? (outcome.success ? "goal reached" : "time limit") : outcome.failure;
  return f;
}

void add_figures(wbtune::record::BenchFigures& figures, const RunFigures& f, const std::string& k) {
  using wbtune::cli::quantile;
  const double steps = static_cast<double>(f.control_us.size());
  figures.set("control_step_us_median_" + k, quantile(f.control_us, 0.5));
  figures.set("control_step_us_p99_" + k, quantile(f.control_us, 0.99));
  figures.set("control_step_cpu_us_median_" + k, quantile(f.cpu_us, 0.5));
  figures.set("qp_us_median_" + k, quantile(f.qp_us, 0.5));
  figures.set("model_us_median_" + k, quantile(f.model_us, 0.5));
  figures.set("build_us_median_" + k, quantile(f.build_us, 0.5));
  figures.set("qp_iterations_median_" + k, quantile(f.iterations, 0.5));
  figures.set("qp_iterations_p99_" + k, quantile(f.iterations, 0.99));
  figures.set("qp_direct_warm_start_fraction_" + k, f.direct_warm_starts / steps);
  if (!f.physics_us.empty()) figures.set("mj_step_us_" + k, quantile(f.physics_us, 0.5));
  figures.set("task_rms_error_mm_" + k, 1e3 * f.task_rms);
  figures.set("rollout_sim_s_" + k, f.sim_time);
  figures.set("rollout_wall_s_" + k, f.wall_time);
  figures.set("rollout_realtime_factor_" + k, f.sim_time / f.wall_time);
  figures.set("fallback_steps_" + k, f.fallbacks);
  figures.set("status_" + k, f.status);
  figures.set("scenario_" + k, f.name);
  if (!f.formulation.empty()) figures.set("formulation_" + k, f.formulation);
}

void run(const std::vector<std::string>& files, double period, bool json) {
  std::vector<RunFigures> runs;
  for (const std::string& file : files) runs.push_back(run_scenario(file, period));
  std::vector<std::string> names;
  std::vector<bool> floating;
  for (const RunFigures& f : runs) {
    names.push_back(f.name);
    floating.push_back(f.floating);
  }
  const std::vector<std::string> suffixes = wbtune::cli::bench_suffixes(names, floating);
  wbtune::record::BenchFigures figures;
  int fallbacks = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    add_figures(figures, runs[i], suffixes[i]);
    fallbacks += runs[i].fallbacks;
  }
  figures.set("fallback_steps", fallbacks);
  if (period > 0.0) figures.set("control_period_s", period);
  wbtune::cli::print_bench_result(figures, json);
}

const wbtune::cli::RegisterCommand reg{
    {"bench", "control", "whole-body control step, physics step and real-time factor over scenarios' nominal trials",
     [](CLI::App& app) {
       static bool json = false;
       static double period = 0.0;
       static std::vector<std::string> scenarios;
       app.add_flag("--json", json, "print one JSON object as the last line");
       app.add_option("--scenario", scenarios,
                      "scenario file to run (repeatable; default: scenarios/obstacle_avoidance.yaml and heavy_weight.yaml)");
       app.add_option("--period", period, "control period in s instead of the scenarios' (a multiple of the physics step)")
           ->check(CLI::PositiveNumber);
       app.callback([] { run(scenarios.empty() ? wbtune::cli::shipped_bench_scenarios() : scenarios, period, json); });
     }}};

}  // namespace
