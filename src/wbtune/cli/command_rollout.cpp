// `wbtune rollout SCENARIO [--omega a,b,...] --out DIR`: one trial, logged like an optimisation trial.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/context_flags.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/optim/rollout_task.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <iostream>

namespace {

struct RolloutArgs {
  std::string scenario, out, omega;
  std::vector<std::string> context;
  bool overwrite = false;
};

const wbtune::cli::RegisterCommand rollout_command{{
    "", "rollout", "Run one trial of a scenario at a given omega (default: the nominal one)",
    [](CLI::App& app) {
      static RolloutArgs args;
      app.add_option("scenario", args.scenario, "Scenario YAML file")->required();
      app.add_option("--omega", args.omega, "Optimisation variables in real units, comma separated");
      app.add_option("--out", args.out, "Output directory (a non-empty one is refused unless --overwrite)")->required();
      wbtune::cli::add_context_option(app, args.context);
      app.add_flag("--overwrite", args.overwrite, "Clear the previous results in --out first");
      app.callback([] {
        std::optional<Eigen::VectorXd> omega;
        if (!args.omega.empty()) omega = wbtune::cli::parse_number_list("--omega", args.omega);
        const wbtune::scenario::TrialRunner runner(wbtune::cli::load_in_context(args.scenario, args.context));
        if (omega) {
          const std::vector<std::string> names = runner.variable_names();
          if (omega->size() != static_cast<Eigen::Index>(names.size()))
            throw wbtune::Error("--omega " + args.omega + ": " + std::to_string(omega->size()) + " values; the scenario has " +
                                std::to_string(names.size()) + " optimisation variables (" + wbtune::joined(names) + ")");
          try {
            wbtune::trajectory::OptimizableTrajectory check = runner.default_trajectory();
            check.set_omega(*omega);
          } catch (const wbtune::Error& e) {
            throw wbtune::Error("--omega " + args.omega + ": " + e.what());
          }
        }
        const wbtune::record::RunSummary summary = wbtune::optim::rollout_task(runner, omega, args.out, &std::cout, args.overwrite);
        std::cout << "rollout: " << (summary.nominal.success ? "success" : "failure") << ", goal error ";
        if (summary.nominal.goal_error_m) std::cout << *summary.nominal.goal_error_m << " m";
        else std::cout << "unknown";
        std::cout << "; results in " << args.out << "\n";
      });
    }}};

}  // namespace
