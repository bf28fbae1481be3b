// wbtune command line: `wbtune <command> ...`; every command registers itself (command_registry.hpp).
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"

#include <CLI/CLI.hpp>
#include <mujoco/mujoco.h>

#include <exception>
#include <iostream>
#include <map>

namespace wbtune::cli {
std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}
int& exit_status() {
  static int status = 0;
  return status;
}
}  // namespace wbtune::cli

int main(int argc, char** argv) {
  using namespace wbtune::cli;
  // MuJoCo would append its warnings to MUJOCO_LOG.TXT in the user's working directory; the
  // simulator already turns them into trial failures, so they only need to be visible here.
  mju_user_warning = [](const char* message) { std::cerr << "mujoco: warning: " << message << "\n"; };
  CLI::App app{"wbtune: Bayesian optimisation of whole-body-control task trajectories"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "wbtune 0.1.0");
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print measured figures (--json: one JSON object on the last line)");
  bench->require_subcommand(1);
  std::map<std::string, CLI::App*> parents{{"", &app}, {"bench", bench}};
  for (const CommandSpec& spec : command_registry()) {
    CLI::App* sub = parents.at(spec.parent)->add_subcommand(spec.name, spec.description);
    spec.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 only says "A subcommand is required" for `wbtune frobnicate`: name the word instead.
    if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-') {
      const CLI::App& top = app;
      const std::string commands = wbtune::joined(top.get_subcommands([](const CLI::App*) { return true; }),
                                                  [](const CLI::App* sub) { return sub->get_name(); });
      std::cerr << "wbtune: unknown command '" << argv[1] << "' (commands: " << commands << ")\n";
      return e.get_exit_code();
    }
    return app.exit(e);
  } catch (const wbtune::Interrupted& e) {  // stopped before anything finished (e.g. in the nominal trial)
    std::cerr << "wbtune: " << e.what() << "\n";
    return kExitInterrupted;
  } catch (const wbtune::Error& e) {
    std::cerr << "wbtune: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wbtune: internal error: " << e.what() << "\n";
    return 3;
  }
  return exit_status();
}
