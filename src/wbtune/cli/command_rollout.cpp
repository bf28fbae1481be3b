// `wbtune rollout SCENARIO [--omega a,b,...] --out DIR`: one trial, logged like an optimisation trial.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <iostream>

namespace {

struct RolloutArgs {
  std::string scenario, out;
  std::vector<double> omega;
};

const wbtune::cli::RegisterCommand rollout_command{{
    "", "rollout", "Run one trial of a scenario at a given omega (default: the nominal one)",
    [](CLI::App& app) {
      static RolloutArgs args;
      app.add_option("scenario", args.scenario, "Scenario YAML file")->required();
      app.add_option("--omega", args.omega, "Optimisation variables in real units, comma separated")->delimiter(',');
      app.add_option("--out", args.out, "Output directory")->required();
      app.callback([] {
        const wbtune::scenario::TrialRunner runner(wbtune::scenario::load_scenario(args.scenario));
        std::optional<Eigen::VectorXd> omega;
        if (!args.omega.empty()) {
          omega = Eigen::Map<const Eigen::VectorXd>(args.omega.data(), static_cast<Eigen::Index>(args.omega.size()));
          if (omega->size() != runner.default_omega().size())
            throw wbtune::Error("--omega has " + std::to_string(omega->size()) + " values; the scenario has " +
                                std::to_string(runner.default_omega().size()) + " optimisation variables");
        }
        const nlohmann::json summary = wbtune::optim::rollout_task(runner, omega, args.out, &std::cout);
        std::cout << "rollout: " << (summary["nominal"]["success"].get<bool>() ? "success" : "failure") << ", goal error "
                  << summary["nominal"]["goal_error_m"].get<double>() << " m; results in " << args.out << "\n";
      });
    }}};

}  // namespace
