#pragma once
// A scenario's trial played by wbtune's own rollout into an executed log, as a trial program
// would write it, for the tests of the routes that read such logs back.
#include "../scenario/scenario_test_support.hpp"

#include "wbtune/execution/reference_files.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <string>

namespace wbtune::execution::testing {

using scenario::testing::read_text;
using scenario::testing::temp_dir;
using scenario::testing::write_temp;

inline scenario::TrialRunner shipped_runner(const std::string& file) {
  return scenario::TrialRunner(scenario::load_scenario(write_temp(file, scenario::testing::shipped_yaml(file))));
}

struct PlayedTrial {
  scenario::TrialOutcome outcome;  // what wbtune's own rollout gave
  std::string log_text;            // its executed log
  std::string id;
};

inline PlayedTrial play(const scenario::TrialRunner& runner, const Eigen::VectorXd& omega, const std::string& name) {
  PlayedTrial played;
  played.id = trial_id(1, omega);
  scenario::TrialLogFiles logs;
  logs.executed_csv = write_temp(name + "_executed.csv", "");
  logs.trial_id = played.id;
  played.outcome = runner.run(omega, logs);
  played.log_text = read_text(logs.executed_csv);
  return played;
}

}  // namespace wbtune::execution::testing
