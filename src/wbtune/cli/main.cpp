// wbtune command line: `wbtune <command> ...`; every command registers itself (command_registry.hpp).
// Exit status: 0 (also for --help and --version), kExitError for any input error, a bad command
// line included (unknown command or flag, missing argument, bad value), kExitInternalError for a bug,
// or what the command set (exit_status()).
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"

#include <CLI/CLI.hpp>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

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

namespace {

std::vector<const CLI::App*> commands_of(const CLI::App& level) {
  return level.get_subcommands([](const CLI::App*) { return true; });
}

// What is wrong with the command words of argv (`bench sample-efficiency`), if anything: a word
// that names no command where one is expected, a flag before the command, or no command at all.
// CLI11 would only say "A subcommand is required" (`wbtune frobnicate`, `wbtune --bogus`), or
// print the top-level help and exit 0 (`wbtune recommend --help`). The arguments of a command
// are CLI11's to check.
std::optional<std::string> bad_command_words(const CLI::App& app, int argc, char** argv) {
  const CLI::App* level = &app;
  std::string words;  // the command words before argv[i]: "", "bench"
  for (int i = 1;; ++i) {
    const std::vector<const CLI::App*> commands = commands_of(*level);
    if (commands.empty()) return std::nullopt;
    const std::string choices = " (" + (words.empty() ? "" : words + " ") +
                                "commands: " + wbtune::joined(commands, [](const CLI::App* c) { return c->get_name(); }) + ")";
    if (i == argc) return "no command given" + (words.empty() ? "" : " after '" + words + "'") + choices;
    const std::string word = argv[i];
    if (word.starts_with('-')) {  // --help and --version are CLI11's; it would not name another flag here
      if (level->get_option_no_throw(word.substr(0, word.find('=')))) return std::nullopt;
      return "unknown flag '" + word + "'" + (words.empty() ? "" : " for '" + words + "'") + "; name a command first" + choices;
    }
    const auto next = std::find_if(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->get_name() == word; });
    if (next == commands.end()) return "unknown command '" + (words.empty() ? word : words + " " + word) + "'" + choices;
    level = *next;
    words += (words.empty() ? "" : " ") + word;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wbtune::cli;
  // MuJoCo would append its warnings to MUJOCO_LOG.TXT in the user's working directory; the
  // simulator already turns them into trial failures, so they only need to be visible here.
  mju_user_warning = [](const char* message) { std::cerr << "mujoco: warning: " << message << "\n"; };
  CLI::App app{"wbtune: Bayesian optimisation of whole-body-control task trajectories"};
  // Set before the commands are added: each copies it.
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    return "wbtune: error: " + CLI::FailureMessage::simple(failed, e);
  });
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
    if (const auto wrong = bad_command_words(app, argc, argv)) {
      std::cerr << "wbtune: error: " << *wrong << "\n";
      return kExitError;
    }
    // --help and --version reach here as CLI11 "errors" of status 0; anything else is a bad
    // command line, which exits like every other input error (CLI11's own codes are 105-114).
    return app.exit(e) == 0 ? 0 : kExitError;
  } catch (const wbtune::Interrupted& e) {  // stopped before anything finished (e.g. in the nominal trial)
    std::cerr << "wbtune: " << e.what() << "\n";
    return kExitInterrupted;
  } catch (const wbtune::Error& e) {
    std::cerr << "wbtune: error: " << e.what() << "\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << "wbtune: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return exit_status();
}
