#include "wbtune/optim/rollout_task.hpp"

#include "wbtune/common/wall_clock.hpp"
#include "wbtune/cost/cost_normaliser.hpp"
#include "wbtune/optim/results_folder.hpp"
#include "wbtune/optim/run_output.hpp"
#include "wbtune/optim/trial_batch.hpp"

#include <chrono>
#include <filesystem>

namespace wbtune::optim {

namespace fs = std::filesystem;

record::RunSummary rollout_task(const scenario::TrialRunner& runner, const std::optional<Eigen::VectorXd>& omega,
                                const std::string& out_dir, std::ostream* progress, bool overwrite) {
  const auto wall_start = WallClock::now();
  const scenario::Scenario& s = runner.scenario();
  const ResultsFolder folder({out_dir, "--out", false, overwrite, input_files(s)});
  TrialRecordLog log(out_dir);
  const std::vector<std::string> names = runner.variable_names();
  cost::CostNormaliser normaliser(runner.scenario().cost);
  const record::TrialRecord t = run_trial(runner, omega.value_or(runner.default_omega()), 0, out_dir, normaliser, {});
  log.append(t);
  log.close();
  print_progress(progress, t, names);
  record::RunSummary summary = base_summary(runner);
  summary.optimizer = "rollout";
  summary.goal = t.goal_m;
  summary.nominal = record::outcome_of(t);
  summary.optimized = record::outcome_of(t);
  summary.trials = 1;
  if (t.success) summary.trials_to_success = 0;
  summary.sim_s = t.sim_s;
  summary.rollout_wall_s = t.rollout_wall_s;
  summary.rollout_realtime_factor = t.rollout_wall_s > 0 ? t.sim_s / t.rollout_wall_s : 0.0;
  summary.wall_s = seconds_since(wall_start);
  record::write_run_summary(fs::path(out_dir) / "summary.json", summary);
  return summary;
}

}  // namespace wbtune::optim
