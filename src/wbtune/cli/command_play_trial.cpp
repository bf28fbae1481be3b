// `wbtune play-trial REFERENCE [--log FILE] [--qpos FILE]`: plays the robot for a trial that
// `optimize --trial-command` (or `serve`) hands out, with wbtune's own MuJoCo rollout of the
// reference's omega on the scenario it names, and writes the executed log (every number to 17
// significant digits) and the scene's qpos log where the reference says. The example trial
// program of examples/trial-programs/ and the tests use it to prove that a trial run outside
// `optimize` is scored exactly as one run inside it.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/execution/reference_files.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <iostream>

namespace {

struct PlayArgs {
  std::string reference, log, qpos;
};

void play(const PlayArgs& args) {
  const wbtune::execution::ReferenceHeader header = wbtune::execution::read_reference_header(args.reference);
  const wbtune::scenario::TrialRunner runner(wbtune::scenario::load_scenario(header.scenario));
  if (header.omega.size() != runner.default_omega().size())
    throw wbtune::Error(args.reference + ": omega.values has " + std::to_string(header.omega.size()) + " values; the scenario " +
                        header.scenario + " has " + std::to_string(runner.default_omega().size()) + " optimisation variables");
  wbtune::scenario::TrialLogFiles logs;
  logs.executed_csv = args.log.empty() ? header.log : args.log;
  logs.qpos_csv = args.qpos.empty() ? header.qpos : args.qpos;
  logs.trial_id = header.trial_id;
  const wbtune::scenario::TrialOutcome outcome = runner.run(header.omega, logs);
  std::cout << "play-trial: trial " << header.trial << " " << (outcome.success ? "reached the goal" : "did not reach the goal")
            << (outcome.failure.empty() ? "" : " (" + outcome.failure + ")") << " at t = " << outcome.sim_time << " s; log "
            << logs.executed_csv << "\n";
}

const wbtune::cli::RegisterCommand play_trial_command{{
    "", "play-trial", "Play the robot for a trial reference: wbtune's own rollout, written as a trial program's log",
    [](CLI::App& app) {
      static PlayArgs args;
      app.add_option("reference", args.reference, "The trial's reference JSON (trial_NNNN_reference.json)")->required();
      app.add_option("--log", args.log, "Where to write the executed log (default: the reference's log.path)");
      app.add_option("--qpos", args.qpos, "Where to write the qpos log (default: the reference's log.qpos_path)");
      app.callback([] { play(args); });
    }}};

}  // namespace
